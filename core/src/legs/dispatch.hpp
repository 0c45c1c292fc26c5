// The one place where a leg's kind is chosen: every stage calls its kind's
// kernel (ups.hpp, pus.hpp, rus.hpp) through visit(). A kind without a kernel of the
// name called is a compile error. Internal to the core.
#pragma once

#include <variant>

#include "paradyn/model.hpp"
#include "pus.hpp"
#include "rus.hpp"
#include "ups.hpp"

namespace paradyn::legs {

// f(kind parameters) for the leg's kind.
template <typename F>
decltype(auto) visit(const Leg& leg, F&& f) {
  return std::visit(std::forward<F>(f), leg.type);
}

// The Leg's type for a kind named in its parameters.
inline LegType type_of(LegKind kind) {
  switch (kind) {
    case LegKind::ups: return UpsLeg{};
    case LegKind::pus: return PusLeg{};
    case LegKind::rus: return RusLeg{};
  }
  return UpsLeg{};
}

}  // namespace paradyn::legs
