#pragma once
// Runtime flags to template arguments: with_flags(a, b, c, f) calls
// f(std::bool_constant<a>{}, std::bool_constant<b>{}, std::bool_constant<c>{}),
// so that a loop instantiated per combination pays nothing per iteration for
// an option that is off (the force loops of forces/).
#include <type_traits>

namespace capsim {

template <typename F>
decltype(auto) with_flag(bool a, F&& f) {
  return a ? f(std::true_type{}) : f(std::false_type{});
}

template <typename F>
decltype(auto) with_flags(bool a, bool b, F&& f) {
  return with_flag(
      a, [&](auto A) -> decltype(auto) { return with_flag(b, [&](auto B) -> decltype(auto) { return f(A, B); }); });
}

template <typename F>
decltype(auto) with_flags(bool a, bool b, bool c, F&& f) {
  return with_flag(a, [&](auto A) -> decltype(auto) {
    return with_flags(b, c, [&](auto B, auto C) -> decltype(auto) { return f(A, B, C); });
  });
}

}  // namespace capsim
