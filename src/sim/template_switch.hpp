#pragma once
// Run-time options to template arguments: with_variant<A, B>(second, f) calls f with
// std::integral_constant of A, or of B when `second` holds, so that a scheme picks an equation group's
// variant once per sweep and the pair loop has no branch per pair (f reads it as decltype(arg)::value).
#include <type_traits>

namespace gs {

template <auto A, auto B, class Fn>
void with_variant(bool second, Fn&& f) {
  static_assert(std::is_same_v<decltype(A), decltype(B)>, "the two variants of one choice");
  if (second)
    f(std::integral_constant<decltype(B), B>{});
  else
    f(std::integral_constant<decltype(A), A>{});
}

}  // namespace gs
