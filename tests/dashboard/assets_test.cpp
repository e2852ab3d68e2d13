#include "dashboard/assets.h"

#include <gtest/gtest.h>

#include <string>

namespace lmsim::dashboard {
namespace {

std::string text(const Asset* a) { return std::string(reinterpret_cast<const char*>(a->data), a->size); }

TEST(Assets, ThePageAndEverythingItLoadsAreCompiledIn) {
  const Asset* page = find_asset("/");
  ASSERT_NE(page, nullptr);
  EXPECT_EQ(std::string(page->path), "/index.html");
  EXPECT_NE(std::string(page->mime).find("text/html"), std::string::npos);
  const std::string html = text(page);
  for (const char* f : {"vendor/uplot/uPlot.iife.min.js", "vendor/uplot/uPlot.min.css", "app.js", "style.css"}) {
    EXPECT_NE(html.find(f), std::string::npos) << f;
    const Asset* a = find_asset(std::string("/") + f);
    ASSERT_NE(a, nullptr) << f;
    EXPECT_GT(a->size, 100u) << f;
  }
  EXPECT_NE(std::string(find_asset("/app.js")->mime).find("javascript"), std::string::npos);
  EXPECT_NE(text(find_asset("/vendor/uplot/LICENSE")).find("MIT"), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);   // nothing from the internet
  EXPECT_EQ(html.find("https://"), std::string::npos);
}

TEST(Assets, UnknownPathIsNone) {
  EXPECT_EQ(find_asset("/nope.js"), nullptr);
  EXPECT_EQ(find_asset("/vendor/uplot/README.md"), nullptr);  // the vendoring note stays in the tree
}

}  // namespace
}  // namespace lmsim::dashboard
