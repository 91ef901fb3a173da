#pragma once
// A load's destination words in a computer's erasable (lgc/uplink/uplink_format.hpp's layouts):
// found by name when a program listed before holds them (SERVICER's RLEM ... TCSM), else
// allocated here. The sender and the receiver use the same table, so a load's payload is the
// sender's words and lands as the receiver's words of the same name and scale.
#include <stdexcept>
#include <string>
#include <vector>

#include "lgc/erasable/registry.hpp"
#include "lgc/uplink/uplink_format.hpp"

namespace lgc::uplink {

inline const ErasableVar& destination(ErasableRegistry& reg, const Destination& d) {
  if (const ErasableVar* v = reg.find(d.name)) {
    if (v->words != d.words || v->scale_b != d.scale_b)
      throw std::logic_error(std::string("uplink destination ") + d.name + " has another size or scale than the load's");
    return *v;
  }
  return reg.allocate(d.name, d.words, d.scale_b, d.unit);
}

// Every layout's destinations, in kLayouts' order (allocated at a program's start).
inline std::vector<std::vector<const ErasableVar*>> destinations(ErasableRegistry& reg) {
  std::vector<std::vector<const ErasableVar*>> out;
  for (const LoadLayout& l : kLayouts) {
    out.emplace_back();
    for (const Destination& d : l.dest)
      if (d.words > 0) out.back().push_back(&destination(reg, d));
  }
  return out;
}

// Why `self` cannot start yet ("" if it can): a listed program that owns some of the load's
// destination words (SERVICER's states, P20's SIGPOS, the CMC's monitoring words) must be listed
// before it, so that it allocates them and this program finds them.
inline std::string owners_listed_before(const std::vector<std::string>& programs, const std::string& self) {
  const auto at = [&](const char* p) {
    for (std::size_t i = 0; i < programs.size(); ++i)
      if (programs[i] == p) return static_cast<long>(i);
    return -1L;
  };
  const long me = at(self.c_str());
  for (const char* owner : {"servicer", "p20", "cmc_monitor"})
    if (at(owner) > me) return std::string(owner) + " holds words " + self + " reads or writes: list " + owner + " before " + self;
  return "";
}

// Adds a downlink entry unless one of that name is on the list (the sender, the receiver and the
// monitoring share words).
template <class List, class Entry>
void add_once(List& list, const ErasableRegistry& reg, Entry e) {
  for (const auto& x : list.entries())
    if (x.name == e.name) return;
  list.add(reg, std::move(e));
}

}  // namespace lgc::uplink
