// The page and everything it loads (sim/dashboard/web: index.html, app.js,
// style.css, the vendored uPlot), compiled into lmsim by embed_assets.cmake,
// so the dashboard needs no files beside the binary and no internet.
//
//   const lmsim::dashboard::Asset* a = lmsim::dashboard::find_asset("/app.js");
//   if (a) reply(a->mime, a->data, a->size);
#pragma once
#include <stddef.h>

#include <string>

namespace lmsim::dashboard {

struct Asset {
  const char* path;  // as requested: "/index.html", "/vendor/uPlot.iife.min.js"
  const char* mime;
  const unsigned char* data;
  size_t size;
};

const Asset* find_asset(const std::string& path);  // "/" is "/index.html"; nullptr if none

}  // namespace lmsim::dashboard
