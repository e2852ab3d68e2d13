// Size hints for avr-gcc 5.4 with LTO (GCC attributes; no effect on what the
// code computes, so host and AVR results stay identical).
//
//   LM_NOINLINE: one copy of a small function that LTO would otherwise paste at
//     every call site (measured: the Text constructor alone cost 390 B that way).
//   LM_NOCLONE: also no constant-propagated clone, so `this` stays a pointer
//     register (2-byte ldd/std per member) instead of absolute addresses (4-byte
//     lds/sts); pays off in member-heavy functions.
//
//   LM_NOINLINE int32_t clamp_term(int32_t v, int32_t limit);
#pragma once

#define LM_NOINLINE __attribute__((noinline))
#define LM_NOCLONE __attribute__((noinline, noclone))
