#include "central/fleet/delta_log.hpp"

#include <string>

namespace pecman::fleet {

DeltaLog::DeltaLog(std::uint64_t max_entries)
    : head_(new Block), tail_(head_), max_entries_(max_entries) {}

DeltaLog::~DeltaLog() {
  Block* b = head_;
  while (b != nullptr) {
    Block* n = b->next.load(std::memory_order_relaxed);
    delete b;
    b = n;
  }
}

core::Result<std::uint64_t> DeltaLog::append(int source, std::vector<core::Segment> walls) {
  const std::uint64_t i = written_;
  if (i >= max_entries_) {
    return core::makeError("map-delta log is full (" + std::to_string(max_entries_) +
                           " entries, ingest.max_deltas); delta from robot " + std::to_string(source) +
                           " with " + std::to_string(walls.size()) + " walls not appended");
  }
  const std::size_t off = static_cast<std::size_t>(i % kBlockSize);
  if (off == 0 && i != 0) {
    Block* b = new Block;
    // Published to readers by the release store of published_ below.
    tail_->next.store(b, std::memory_order_release);
    tail_ = b;
  }
  WallDelta& e = tail_->entries[off].delta;
  e.source = source;
  e.seq = i;
  e.walls = std::move(walls);
  written_ = i + 1;
  published_.store(i + 1, std::memory_order_release);
  return i;
}

const WallDelta* DeltaLog::Cursor::next() {
  if (index_ >= limit_) {
    limit_ = log_->published_.load(std::memory_order_acquire);
    if (index_ >= limit_) return nullptr;
  }
  const auto* block = static_cast<const DeltaLog::Block*>(block_);
  const std::size_t off = static_cast<std::size_t>(index_ % kBlockSize);
  if (off == 0 && index_ != 0) {
    block = block->next.load(std::memory_order_acquire);
    block_ = block;
  }
  ++index_;
  return &block->entries[off].delta;
}

}  // namespace pecman::fleet
