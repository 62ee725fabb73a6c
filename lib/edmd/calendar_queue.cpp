#include "edmd/calendar_queue.hpp"

#include <algorithm>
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
  crowd_limit_ = crowded_heap;
}

void CalendarQueue::narrow_if_crowded() {
  double earliest = entries_[heap_.front()].time, latest = earliest;
  for (const std::uint32_t i : heap_) latest = std::max(latest, entries_[i].time);
  const double width = 1.0 / inverse_width_;
  // Events of one instant are not split by any width; else about 4 events per bucket, at least
  // halving the width and at most 64-fold in one step.
  if (latest > earliest) {
    const double target = 4.0 * (latest - earliest) / static_cast<double>(heap_.size());
    const double narrower = std::clamp(target, width / 64, width / 2);
    std::vector<std::uint32_t> pending;
    pending.reserve(pending_);
    for (std::uint32_t i = 0; i < where_.size(); ++i)
      if (where_[i] != Where::nowhere) pending.push_back(i);
    heap_.clear();
    std::fill(bucket_heads_.begin(), bucket_heads_.end(), none);
    overflow_head_ = none;
    pending_ = 0;
    inverse_width_ = 1.0 / narrower;
    current_ = bucket_of(earliest);  // the earliest pending event's bucket: nothing is earlier
    for (const std::uint32_t i : pending) insert(i, entries_[i].time);
  }
  // A heap that stays crowded (one instant, or a width already fine) is looked at again only once
  // it has doubled, so the scan stays rare.
  crowd_limit_ = std::max(crowded_heap, 2 * heap_.size());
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
  if (heap_.size() > crowd_limit_) narrow_if_crowded();
  return heap_.front();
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
