// rptdem/core/events.hpp: what happened at a contact during one evaluate(), as data.
// Counting, logging and deleting contacts is the host's job.
#pragma once

#include <cstdint>

namespace rptdem {

/// Bit flags a law sets in its result. Combine with |, test with has().
enum class contact_event : std::uint8_t {
  none = 0,
  slipping = 1u << 0,    ///< a frictional unit is at its Coulomb limit this step
  slip_onset = 1u << 1,  ///< ...and was not at the previous step
  separated = 1u << 2,   ///< the contact is open (gap > reference gap): it carries nothing
  crept = 1u << 3,       ///< RPT relaxed a shear force this step
  bond_broke = 1u << 4,  ///< at least one bonded element broke this step (details in result)
};

constexpr contact_event operator|(contact_event a, contact_event b) {
  return static_cast<contact_event>(static_cast<std::uint8_t>(a) | static_cast<std::uint8_t>(b));
}
constexpr contact_event& operator|=(contact_event& a, contact_event b) { return a = a | b; }
constexpr bool has(contact_event set, contact_event flag) {
  return (static_cast<std::uint8_t>(set) & static_cast<std::uint8_t>(flag)) != 0;
}

/// How a bonded element broke.
enum class break_mode : std::uint8_t { none = 0, tension = 1, shear = 2 };

}  // namespace rptdem
