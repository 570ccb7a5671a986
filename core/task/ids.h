// Strong index types: mixing an atom index with a fluent index, or an action
// with an event, does not compile.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>

namespace pddl::core {

template <class Tag>
class Id {
 public:
  constexpr Id() = default;
  constexpr explicit Id(std::int32_t value) : value_(value) {}
  constexpr std::int32_t value() const { return value_; }
  constexpr std::size_t index() const { return static_cast<std::size_t>(value_); }
  constexpr bool valid() const { return value_ >= 0; }
  constexpr auto operator<=>(const Id&) const = default;
  static constexpr Id none() { return Id(); }

 private:
  std::int32_t value_ = -1;
};

using AtomId = Id<struct AtomTag>;              // a ground proposition
using NumVarId = Id<struct NumVarTag>;          // a ground numeric fluent
using ActionId = Id<struct ActionTag>;          // a ground instantaneous action
using EventId = Id<struct EventTag>;            // a ground event
using ProcessId = Id<struct ProcessTag>;        // a ground process
using DurativeId = Id<struct DurativeTag>;      // a ground durative action
using ExternalId = Id<struct ExternalTag>;      // a bound external function

}  // namespace pddl::core

template <class Tag>
struct std::hash<pddl::core::Id<Tag>> {
  std::size_t operator()(pddl::core::Id<Tag> id) const noexcept {
    return std::hash<std::int32_t>()(id.value());
  }
};
