#include "sim/core/bus.hpp"

#include <lcm/lcm-cpp.hpp>

#include <exception>
#include <regex>
#include <utility>
#include <unordered_map>

namespace bus {

namespace {
constexpr std::string_view kInProcess = "memq://";
constexpr std::string_view kLcmMemq = "lcm-memq://";
}  // namespace

struct Bus::Impl {
  // --- memq:// (bench in-process) ---
  struct Sub {
    std::regex pattern;
    RawHandler handler;
  };
  struct Queued {
    int channel_id;
    std::size_t offset;
    int size;
  };
  bool in_process = false;
  std::vector<Sub> subs;
  std::vector<std::string> channels;                       // channel id -> name
  std::unordered_map<std::string, int> channel_ids;        // name -> id
  std::vector<std::vector<int>> routes;                    // channel id -> subscription indices
  std::vector<std::uint8_t> queue_bytes, delivering_bytes;
  std::vector<Queued> queue, delivering;

  int channel_id(const std::string& name) {
    auto it = channel_ids.find(name);
    if (it != channel_ids.end()) return it->second;
    const int id = static_cast<int>(channels.size());
    channels.push_back(name);
    channel_ids.emplace(name, id);
    routes.emplace_back();
    for (std::size_t s = 0; s < subs.size(); ++s)
      if (std::regex_match(name, subs[s].pattern)) routes.back().push_back(static_cast<int>(s));
    return id;
  }

  // --- liblcm ---
  std::unique_ptr<lcm::LCM> lcm;
  // liblcm is C: an exception must not unwind through it, so a handler's exception is held
  // here and rethrown once liblcm has returned.
  std::exception_ptr pending;
  struct LcmHandler {
    Impl* impl;
    RawHandler handler;
  };
  std::vector<std::unique_ptr<LcmHandler>> lcm_subs;
  static void on_lcm(const lcm::ReceiveBuffer* rbuf, const std::string& channel, LcmHandler* h) {
    if (h->impl->pending) return;
    try {
      h->handler(channel, static_cast<const std::uint8_t*>(rbuf->data), static_cast<int>(rbuf->data_size));
    } catch (...) {
      h->impl->pending = std::current_exception();
    }
  }
  void rethrow_pending() {
    if (pending) std::rethrow_exception(std::exchange(pending, nullptr));
  }
};

Bus::Bus(const std::string& url) : url_(url), impl_(std::make_unique<Impl>()) {
  if (url == kInProcess) {
    impl_->in_process = true;
    impl_->queue.reserve(256);
    impl_->delivering.reserve(256);
    impl_->queue_bytes.reserve(1 << 16);
    impl_->delivering_bytes.reserve(1 << 16);
    return;
  }
  const std::string lcm_url = url.rfind(kLcmMemq, 0) == 0 ? std::string("memq://") : url;
  impl_->lcm = std::make_unique<lcm::LCM>(lcm_url);
  if (!impl_->lcm->good())
    throw Error("bus: cannot open LCM URL '" + url +
                "' (for udpm on a host without network, run tools/setup.sh as root to add the "
                "multicast route on loopback)");
}

Bus::~Bus() = default;

bool Bus::in_process() const { return impl_->in_process; }

void Bus::publish_raw(const std::string& channel, const void* data, int size) {
  if (!impl_->in_process) {
    if (impl_->lcm->publish(channel, data, static_cast<unsigned>(size)) != 0)
      throw Error("bus: publish failed on " + channel + " (" + url_ + ")");
    return;
  }
  auto& q = *impl_;
  const int id = q.channel_id(channel);
  const std::size_t off = q.queue_bytes.size();
  const auto* p = static_cast<const std::uint8_t*>(data);
  q.queue_bytes.insert(q.queue_bytes.end(), p, p + size);
  q.queue.push_back({id, off, size});
}

void Bus::subscribe_raw(const std::string& channel_pattern, RawHandler handler) {
  if (!impl_->in_process) {
    impl_->lcm_subs.push_back(std::make_unique<Impl::LcmHandler>(Impl::LcmHandler{impl_.get(), std::move(handler)}));
    impl_->lcm->subscribeFunction(channel_pattern, &Impl::on_lcm, impl_->lcm_subs.back().get());
    return;
  }
  auto& q = *impl_;
  std::regex re;
  try {
    re = std::regex(channel_pattern, std::regex::ECMAScript | std::regex::optimize);
  } catch (const std::regex_error& e) {
    throw Error("bus: bad channel pattern '" + channel_pattern + "': " + e.what());
  }
  const int s = static_cast<int>(q.subs.size());
  q.subs.push_back({std::move(re), std::move(handler)});
  for (std::size_t id = 0; id < q.channels.size(); ++id)
    if (std::regex_match(q.channels[id], q.subs.back().pattern)) q.routes[id].push_back(s);
}

int Bus::deliver() {
  if (!impl_->in_process) {
    int n = 0;
    while (impl_->lcm->handleTimeout(0) > 0) {
      ++n;
      impl_->rethrow_pending();
    }
    return n;
  }
  auto& q = *impl_;
  int delivered = 0;
  // Handlers may publish while we deliver: they append to the (swapped-out) queue, which the
  // next pass delivers, so order stays first-published, first-delivered.
  while (!q.queue.empty()) {
    q.delivering.swap(q.queue);
    q.delivering_bytes.swap(q.queue_bytes);
    q.queue.clear();
    q.queue_bytes.clear();
    for (const auto& m : q.delivering) {
      const std::string& ch = q.channels[static_cast<std::size_t>(m.channel_id)];
      const std::uint8_t* data = q.delivering_bytes.data() + m.offset;
      for (int s : q.routes[static_cast<std::size_t>(m.channel_id)]) q.subs[static_cast<std::size_t>(s)].handler(ch, data, m.size);
      ++delivered;
    }
  }
  return delivered;
}

int Bus::wait_and_deliver(int timeout_ms) {
  if (impl_->in_process) return deliver();
  int n = 0;
  if (impl_->lcm->handleTimeout(timeout_ms) > 0) ++n;
  impl_->rethrow_pending();
  return n + deliver();
}

}  // namespace bus
