// How much of a round sensor spot lies over a band of tape: the exact area of
// a disc between two parallel lines, as a fraction of the disc. Used by
// Track::black_fraction with the local distance to a segment (exact for a
// straight, and for an arc whose radius is much larger than the spot).
//
//   double f = lmsim::world::disc_fraction_in_strip(1.0, 1.0, 0.25);   // on the edge: 0.5
#pragma once

namespace lmsim::world {

// Fraction of a disc of radius r lying on the side u <= a of a line at signed
// distance a from its centre: 0 for a <= -r, 1 for a >= r.
double disc_fraction_below(double a_cm, double radius_cm);

// Fraction of a disc of radius r whose centre is `offset_cm` from the centre
// line of a strip of half-width `half_width_cm`. r = 0 is a point sample
// (1 inside or on the edge, 0 outside).
double disc_fraction_in_strip(double offset_cm, double half_width_cm, double radius_cm);

}  // namespace lmsim::world
