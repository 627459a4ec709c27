#pragma once
// The tests of the incompressible scheme skip in a build without it (GRAVELSPH_WITH_ISPH=OFF), where
// numerics.scheme = "isph" is not an allowed value.
#include <gtest/gtest.h>

#include <string_view>

#include "sim/styles.hpp"

namespace gs::test {

inline bool built_with(std::string_view scheme) {
  for (const SchemeStyle& s : scheme_styles())
    if (s.name == scheme) return true;
  return false;
}

}  // namespace gs::test

#define GRAVELSPH_SKIP_WITHOUT_ISPH() \
  if (!gs::test::built_with("isph")) GTEST_SKIP() << "built without the isph scheme"
