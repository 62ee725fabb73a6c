#include "edmd/calendar_queue.hpp"

#include <bit>

namespace hardpack {

void CalendarQueue::reset(std::size_t particles, double bucket_width, std::size_t bucket_count) {
  entries_.assign(particles, Entry{});
  where_.assign(particles, Where::nowhere);
  heap_.clear();
  bucket_count = std::bit_ceil(bucket_count < 2 ? std::size_t{2} : bucket_count);
  bucket_heads_.assign(bucket_count, none);
  mask_ = bucket_count - 1;
  overflow_head_ = none;
  pending_ = 0;
  inverse_width_ = 1.0 / bucket_width;
  current_ = 0;
}

std::int64_t CalendarQueue::bucket_of(double time) const {
  const double b = std::floor(time * inverse_width_);
  // Far-future times (and infinity is excluded by the caller) are clamped: they live in the overflow.
  return b < 4.0e18 ? static_cast<std::int64_t>(b) : std::int64_t{4'000'000'000'000'000'000};
}

void CalendarQueue::insert(std::uint32_t i, double time) {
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

void CalendarQueue::remove(std::uint32_t i) {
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

std::uint32_t CalendarQueue::next() {
  if (pending_ == 0) return none;
  while (heap_.empty()) {
    ++current_;
    if ((static_cast<std::uint64_t>(current_) & mask_) == 0) {
      // A full turn of the calendar: file the overflow events that are now within reach.
      std::uint32_t i = overflow_head_;
      overflow_head_ = none;
      while (i != none) {
        const std::uint32_t following = entries_[i].next;
        --pending_;
        insert(i, entries_[i].time);
        i = following;
      }
    }
    std::uint32_t& head = bucket_heads_[static_cast<std::uint64_t>(current_) & mask_];
    std::uint32_t i = head;
    head = none;
    while (i != none) {
      const std::uint32_t following = entries_[i].next;
      heap_push(i);
      i = following;
    }
  }
  return heap_.front();
}

void CalendarQueue::push_list(std::uint32_t& head, std::uint32_t i) {
  Entry& e = entries_[i];
  e.prev = none;
  e.next = head;
  if (head != none) entries_[head].prev = i;
  head = i;
}

void CalendarQueue::unlink_list(std::uint32_t& head, std::uint32_t i) {
  Entry& e = entries_[i];
  if (e.prev != none) entries_[e.prev].next = e.next; else head = e.next;
  if (e.next != none) entries_[e.next].prev = e.prev;
}

void CalendarQueue::heap_push(std::uint32_t i) {
  where_[i] = Where::heap;
  heap_.push_back(i);
  sift_up(static_cast<std::uint32_t>(heap_.size() - 1));
}

void CalendarQueue::heap_remove(std::uint32_t i) {
  const std::uint32_t position = entries_[i].prev;
  const std::uint32_t last = heap_.back();
  heap_.pop_back();
  if (last == i) return;
  place(position, last);
  sift_up(position);
  sift_down(entries_[last].prev);
}

void CalendarQueue::heap_move(std::uint32_t i, double time) {
  entries_[i].time = time;
  sift_up(entries_[i].prev);
  sift_down(entries_[i].prev);
}

void CalendarQueue::sift_up(std::uint32_t position) {
  const std::uint32_t i = heap_[position];
  while (position > 0) {
    const std::uint32_t parent = (position - 1) / 2;
    if (!earlier(i, heap_[parent])) break;
    place(position, heap_[parent]);
    position = parent;
  }
  place(position, i);
}

void CalendarQueue::sift_down(std::uint32_t position) {
  const std::uint32_t i = heap_[position];
  const auto size = static_cast<std::uint32_t>(heap_.size());
  while (true) {
    std::uint32_t child = 2 * position + 1;
    if (child >= size) break;
    if (child + 1 < size && earlier(heap_[child + 1], heap_[child])) ++child;
    if (!earlier(heap_[child], i)) break;
    place(position, heap_[child]);
    position = child;
  }
  place(position, i);
}

}  // namespace hardpack
