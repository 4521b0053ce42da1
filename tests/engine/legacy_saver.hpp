// tests/engine/legacy_saver.hpp: writes a simulation in the layout of checkpoint versions 1-4,
// which stored records and law states as their bytes, padding included, so that the tests
// can check that load() still reads them.
#pragma once

#include "engine/checkpoint.hpp"

#include <cstdint>
#include <vector>

namespace rptdem::test {

template <class W>
struct raw_saver : engine::detail::saver<W> {
  template <class T>
  void record(const T& x) { this->w.put_bytes(&x, sizeof x); }
  template <class T>
  void records(const std::vector<T>& v) {
    this->w.put(static_cast<std::uint64_t>(v.size()));
    this->w.put_bytes(v.data(), v.size() * sizeof(T));
  }
  template <class Law>
  void states(const std::vector<typename Law::state>& v) { records(v); }
};

}  // namespace rptdem::test
