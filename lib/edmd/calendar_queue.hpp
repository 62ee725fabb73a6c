#pragma once
// Calendar queue for event-driven MD with one pending event per particle (Paul, J. Comput. Phys.
// 221, 615 (2007); the current-window tree as in Smallenburg 2022).
//
// Time is cut into buckets of width w. Events of the current bucket sit in a small binary heap; events
// of the next `bucket_count` buckets sit, unsorted, in per-bucket doubly linked lists; later ones in
// an overflow list that is re-filed once per turn of the calendar. With w chosen so that a bucket holds
// a few events, insertion, removal and extraction of the minimum are O(1) on average, independent of N.
// When the current bucket's heap grows past 64 events (the events came closer in time since w was
// chosen: a deposit settling), w narrows to about 4 events per bucket and every event is re-filed.
// Events leave in the order of (time, index) whatever w is, so w never changes a trajectory.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace hardpack {

class CalendarQueue {
 public:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  // Empties the queue for `particles` entries, with time origin 0 and the given bucket width.
  void reset(std::size_t particles, double bucket_width, std::size_t bucket_count);

  // Sets particle i's event time (infinity: no event), replacing its previous one.
  void update(std::uint32_t i, double time) {
    if (where_[i] == Where::heap && time < std::numeric_limits<double>::infinity() && bucket_of(time) <= current_) {
      heap_move(i, time);  // stays in the current bucket: one sift instead of a removal and an insertion
      return;
    }
    remove(i);
    insert(i, time);
  }

  // The particle with the earliest event, or `none` when no event is pending.
  std::uint32_t next();

  double time(std::uint32_t i) const { return entries_[i].time; }
  std::size_t bytes() const {
    return entries_.size() * sizeof(Entry) + where_.size() * sizeof(Where) +
           (heap_.capacity() + bucket_heads_.size()) * sizeof(std::uint32_t);
  }

 private:
  enum class Where : std::uint8_t { nowhere, heap, bucket, overflow };
  // 16 bytes; where each entry sits is kept in a byte array beside (memory per particle matters).
  struct Entry {
    double time = std::numeric_limits<double>::infinity();
    std::uint32_t prev = none, next = none;  // bucket or overflow list links; heap position when in the heap
  };

  void insert(std::uint32_t i, double time);
  void remove(std::uint32_t i);
  void push_list(std::uint32_t& head, std::uint32_t i);
  void unlink_list(std::uint32_t& head, std::uint32_t i);
  void heap_push(std::uint32_t i);
  void heap_remove(std::uint32_t i);
  void heap_move(std::uint32_t i, double time);
  void sift_up(std::uint32_t position);
  void sift_down(std::uint32_t position);
  void place(std::uint32_t position, std::uint32_t i) {
    heap_[position] = i;
    entries_[i].prev = position;
  }
  bool earlier(std::uint32_t a, std::uint32_t b) const {
    const double ta = entries_[a].time, tb = entries_[b].time;
    return ta < tb || (ta == tb && a < b);  // ties broken by index: the order never depends on history
  }
  std::int64_t bucket_of(double time) const;
  void narrow_if_crowded();
  static constexpr std::size_t crowded_heap = 64;

  std::vector<Entry> entries_;
  std::vector<Where> where_;  // the bucket itself is recomputed from the time: no need to store it
  std::vector<std::uint32_t> heap_;
  std::vector<std::uint32_t> bucket_heads_;
  std::uint32_t overflow_head_ = none;
  std::size_t pending_ = 0;
  double inverse_width_ = 1.0;
  std::int64_t current_ = 0;  // absolute index of the bucket the heap holds
  std::uint64_t mask_ = 0;
  std::size_t crowd_limit_ = crowded_heap;  // the heap size at which narrow_if_crowded() looks again
};

// The per-event operations, inline: update() runs on every event (one or two per collision).
inline std::int64_t CalendarQueue::bucket_of(double time) const {
  const double b = std::floor(time * inverse_width_);
  // Far-future times (and infinity is excluded by the caller) are clamped: they live in the overflow.
  return b < 4.0e18 ? static_cast<std::int64_t>(b) : std::int64_t{4'000'000'000'000'000'000};
}

inline void CalendarQueue::insert(std::uint32_t i, double time) {
  Entry& e = entries_[i];
  e.time = time;
  if (!(time < std::numeric_limits<double>::infinity())) {
    where_[i] = Where::nowhere;
    return;
  }
  ++pending_;
  const std::int64_t bucket = bucket_of(time);
  if (bucket <= current_) {
    heap_push(i);
  } else if (bucket - current_ < static_cast<std::int64_t>(bucket_heads_.size())) {
    where_[i] = Where::bucket;
    push_list(bucket_heads_[static_cast<std::uint64_t>(bucket) & mask_], i);
  } else {
    where_[i] = Where::overflow;
    push_list(overflow_head_, i);
  }
}

inline void CalendarQueue::remove(std::uint32_t i) {
  const Entry& e = entries_[i];
  switch (where_[i]) {
    case Where::nowhere: return;
    case Where::heap: heap_remove(i); break;
    case Where::bucket: unlink_list(bucket_heads_[static_cast<std::uint64_t>(bucket_of(e.time)) & mask_], i); break;
    case Where::overflow: unlink_list(overflow_head_, i); break;
  }
  where_[i] = Where::nowhere;
  --pending_;
}

inline void CalendarQueue::push_list(std::uint32_t& head, std::uint32_t i) {
  Entry& e = entries_[i];
  e.prev = none;
  e.next = head;
  if (head != none) entries_[head].prev = i;
  head = i;
}

inline void CalendarQueue::unlink_list(std::uint32_t& head, std::uint32_t i) {
  Entry& e = entries_[i];
  if (e.prev != none) entries_[e.prev].next = e.next; else head = e.next;
  if (e.next != none) entries_[e.next].prev = e.prev;
}

}  // namespace hardpack
