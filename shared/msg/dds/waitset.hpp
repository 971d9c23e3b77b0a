// WaitSet: one thread blocks until readers have data and runs their
// callbacks; any thread can stop it at once through a guard condition.
//
// Design: a Cyclone waitset with one read condition per attached reader
// (triggers on NOT_READ samples, so a callback that takes nothing does not
// spin) and one guard condition for shutdown. No sleeps, no polling: a stop
// request wakes a blocked dispatch() immediately. Callbacks run on the thread
// that calls dispatch()/run(), one after another, in attach order.
// Thread safety: attach() before dispatching starts; dispatch()/run() from one
// thread; requestStop() and StopToken::requestStop() from any thread.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <functional>
#include <memory>

#include "shared/msg/dds/endpoint.hpp"

namespace pecman::dds {

/// Copyable handle that stops a WaitSet from anywhere. Using it after the
/// WaitSet is gone is harmless (the guard handle is then invalid).
class StopToken {
 public:
  void requestStop() const noexcept { dds_set_guardcondition(guard_, true); }

 private:
  friend class WaitSet;
  explicit StopToken(dds_entity_t guard) : guard_(guard) {}
  dds_entity_t guard_;
};

class WaitSet {
 public:
  static Result<WaitSet> create(const Participant& participant);
  WaitSet(WaitSet&&) noexcept;
  WaitSet& operator=(WaitSet&&) noexcept;
  ~WaitSet();

  /// Calls on_data() whenever `reader` has unread samples; the callback
  /// should take them (Reader<T>::take).
  Result<void> attach(const Endpoint& reader, std::function<void()> on_data);
  template <class T>
  Result<void> attach(const Reader<T>& reader, std::function<void()> on_data) {
    return attach(reader.endpoint(), std::move(on_data));
  }

  /// Waits up to `timeout` and runs the callbacks of the readers with data.
  /// Returns how many callbacks ran: 0 after a timeout or once stopped.
  Result<std::size_t> dispatch(std::chrono::nanoseconds timeout);
  /// dispatch() until requestStop(); returns on stop or the first error.
  Result<void> run();

  void requestStop() const noexcept;
  bool stopRequested() const;
  /// Clears a stop request so run() can be used again.
  Result<void> clearStop();
  StopToken stopToken() const;

 private:
  struct State;
  explicit WaitSet(std::unique_ptr<State> s);
  std::unique_ptr<State> s_;
};

}  // namespace pecman::dds
