#include "central/fleet/delta_log.hpp"

#include <algorithm>

namespace pecman::fleet {

// One per cursor, on its own line. position: entries below it are never
// touched again by the reader (reader: release at the end of a read; writer:
// acquire, under mu_). busy / evicted: the handshake (seq_cst both sides).
struct alignas(64) DeltaLog::ReaderSlot {
  std::atomic<std::uint64_t> position{0};
  std::atomic<bool> busy{false};
  std::atomic<bool> evicted{true};  // true: the next read starts with a snapshot
  bool in_use = false;              // mu_
};

DeltaLog::DeltaLog(std::uint64_t capacity)
    : capacity_(std::max<std::uint64_t>(capacity, 2 * kBlockSize)),
      tail_(new Block),
      head_(tail_) {}

DeltaLog::~DeltaLog() {
  Block* b = head_;
  while (b != nullptr) {
    Block* n = b->next.load(std::memory_order_relaxed);
    delete b;
    b = n;
  }
}

std::uint64_t DeltaLog::append(int source, std::vector<core::Segment> walls,
                               std::size_t fleet_new) {
  const std::uint64_t i = written_;
  const std::size_t off = static_cast<std::size_t>(i % kBlockSize);
  WallDelta& e = tail_->entries[off].delta;
  e.source = source;
  e.seq = i;
  e.fleet_new = std::min(fleet_new, walls.size());
  e.walls = std::move(walls);
  const bool block_full = off == kBlockSize - 1;
  if (block_full) {
    // Linked before entry i is published: a reader past it finds the next block.
    Block* b = new Block;
    tail_->next.store(b, std::memory_order_release);
    tail_ = b;
    blocks_.fetch_add(1, std::memory_order_relaxed);
  }
  written_ = i + 1;
  published_.store(i + 1, std::memory_order_release);
  if (block_full) {
    std::lock_guard lock(mu_);
    maintain();
  }
  return i;
}

void DeltaLog::maintain() {
  trimTo(pinnedFrom(0));
  if (written_ - base_seq_ >= capacity_) trimTo(pinnedFrom(written_ - capacity_ / 2));
}

std::uint64_t DeltaLog::pinnedFrom(std::uint64_t evict_below) {
  std::uint64_t lo = written_;
  for (const auto& r : readers_) {
    if (!r->in_use) continue;
    const std::uint64_t pos = r->position.load(std::memory_order_acquire);
    if (!r->evicted.load(std::memory_order_seq_cst) && pos < evict_below) {
      r->evicted.store(true, std::memory_order_seq_cst);
      evictions_.fetch_add(1, std::memory_order_relaxed);
    }
    // Evicted and not busy: its next read sees `evicted` before any block.
    if (r->evicted.load(std::memory_order_seq_cst) && !r->busy.load(std::memory_order_seq_cst))
      continue;
    lo = std::min(lo, pos);
  }
  return lo;
}

void DeltaLog::trimTo(std::uint64_t upto) {
  while (base_seq_ + kBlockSize <= upto) {
    Block* b = head_;
    for (Slot& s : b->entries) {
      WallDelta& d = s.delta;
      const auto src = static_cast<std::size_t>(std::max(d.source, 0));
      if (base_fleet_.size() <= src) {
        base_fleet_.resize(src + 1);
        base_own_.resize(src + 1);
      }
      const auto split = d.walls.begin() + static_cast<std::ptrdiff_t>(d.fleet_new);
      base_fleet_[src].insert(base_fleet_[src].end(), d.walls.begin(), split);
      base_own_[src].insert(base_own_[src].end(), split, d.walls.end());
      base_walls_.fetch_add(d.walls.size(), std::memory_order_relaxed);
    }
    head_ = b->next.load(std::memory_order_relaxed);  // full block: linked
    delete b;
    base_seq_ += kBlockSize;
    blocks_.fetch_sub(1, std::memory_order_relaxed);
    trimmed_.store(base_seq_, std::memory_order_relaxed);
  }
}

void DeltaLog::snapshot(int filter, std::vector<core::Segment>& out) const {
  out.clear();
  for (std::size_t s = 0; s < base_fleet_.size(); ++s) {
    if (filter != kFleet && static_cast<std::size_t>(filter) != s) continue;
    out.insert(out.end(), base_fleet_[s].begin(), base_fleet_[s].end());
    if (filter != kFleet) out.insert(out.end(), base_own_[s].begin(), base_own_[s].end());
  }
}

DeltaLog::Stats DeltaLog::stats() const {
  Stats s;
  s.published = size();
  s.trimmed = trimmed_.load(std::memory_order_relaxed);
  s.blocks = blocks_.load(std::memory_order_relaxed);
  s.base_walls = base_walls_.load(std::memory_order_relaxed);
  s.evictions = evictions_.load(std::memory_order_relaxed);
  s.resyncs = resyncs_.load(std::memory_order_relaxed);
  return s;
}

DeltaLog::Cursor DeltaLog::cursor(int filter) {
  std::lock_guard lock(mu_);
  ReaderSlot* slot = nullptr;
  for (auto& r : readers_) {
    if (!r->in_use) slot = r.get();
  }
  if (slot == nullptr) slot = readers_.emplace_back(std::make_unique<ReaderSlot>()).get();
  slot->in_use = true;
  slot->busy.store(false, std::memory_order_relaxed);
  slot->evicted.store(true, std::memory_order_seq_cst);
  slot->position.store(base_seq_, std::memory_order_relaxed);
  return Cursor(this, slot, filter);
}

DeltaLog::Cursor::Cursor(Cursor&& o) noexcept
    : log_(o.log_),
      slot_(std::exchange(o.slot_, nullptr)),
      filter_(o.filter_),
      synced_(o.synced_),
      block_(o.block_),
      index_(o.index_),
      limit_(o.limit_),
      scratch_(std::move(o.scratch_)) {}

DeltaLog::Cursor& DeltaLog::Cursor::operator=(Cursor&& o) noexcept {
  if (this != &o) {
    release();
    log_ = o.log_;
    slot_ = std::exchange(o.slot_, nullptr);
    filter_ = o.filter_;
    synced_ = o.synced_;
    block_ = o.block_;
    index_ = o.index_;
    limit_ = o.limit_;
    scratch_ = std::move(o.scratch_);
  }
  return *this;
}

DeltaLog::Cursor::~Cursor() {
  release();
}

void DeltaLog::Cursor::release() {
  if (slot_ == nullptr) return;
  std::lock_guard lock(log_->mu_);
  slot_->in_use = false;
  slot_ = nullptr;
}

bool DeltaLog::Cursor::enter() {
  slot_->busy.store(true, std::memory_order_seq_cst);
  return !slot_->evicted.load(std::memory_order_seq_cst);
}

void DeltaLog::Cursor::resync(ReadReport& rep) {
  std::lock_guard lock(log_->mu_);
  rep.snapshot = true;
  rep.evicted = synced_;
  if (synced_) log_->resyncs_.fetch_add(1, std::memory_order_relaxed);
  synced_ = true;
  log_->snapshot(filter_, scratch_);
  index_ = log_->base_seq_;
  limit_ = index_;
  block_ = log_->head_;
  slot_->position.store(index_, std::memory_order_release);
  slot_->evicted.store(false, std::memory_order_seq_cst);
}

const WallDelta* DeltaLog::Cursor::step() {
  if (index_ >= limit_) {
    limit_ = log_->published_.load(std::memory_order_acquire);
    if (index_ >= limit_) return nullptr;
  }
  const auto* block = static_cast<const DeltaLog::Block*>(block_);
  const std::size_t off = static_cast<std::size_t>(index_ % kBlockSize);
  // The last entry of a block: the writer linked the next one before publishing it.
  if (off == kBlockSize - 1) block_ = block->next.load(std::memory_order_acquire);
  ++index_;
  return &block->entries[off].delta;
}

void DeltaLog::Cursor::leave() {
  slot_->position.store(index_, std::memory_order_release);
  slot_->busy.store(false, std::memory_order_release);
}

}  // namespace pecman::fleet
