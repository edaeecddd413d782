#pragma once
// The effects a scene calls for (bonds, shear springs, damping, rotation, wall friction, ...) are
// runtime facts decided once per run; the kernels take them as template flags, so that the inner
// loops carry no branch on them. with_flags turns the runtime flags into template arguments:
//
//   with_flags([&]<bool Bonds, bool Shear>() { return ...; }, has_bonds, needs_shear)
//
// calls the lambda's instantiation for the flags' values. Every combination is instantiated (2^n for
// n flags), and one more effect is one more argument here instead of a doubled chain of branches.
namespace kolsky {

template <bool... Chosen, class Make>
auto with_flags(Make&& make) {
  return make.template operator()<Chosen...>();
}

template <bool... Chosen, class Make, class... Flags>
auto with_flags(Make&& make, bool first, Flags... rest) {
  if (first) return with_flags<Chosen..., true>(make, rest...);
  return with_flags<Chosen..., false>(make, rest...);
}

}  // namespace kolsky
