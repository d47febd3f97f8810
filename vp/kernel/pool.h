// Allocation-free bookkeeping for a model's in-flight transactions: an
// object pool (objects reused once the model is done with them, all freed
// with the pool) and a small map from a payload to its record, a vector
// searched linearly — as many entries as there are transactions in flight,
// a handful, so no tree node or hash bucket is allocated per transaction.
#pragma once

#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace vp {

template <class T>
class ObjectPool {
 public:
  // An object equal to T{} (reused or new), owned by the pool.
  T* acquire() {
    if (free_.empty()) {
      all_.push_back(std::make_unique<T>());
      return all_.back().get();
    }
    T* t = free_.back();
    free_.pop_back();
    *t = T{};
    return t;
  }
  void release(T* t) { free_.push_back(t); }
  size_t allocated() const { return all_.size(); }

 private:
  std::vector<std::unique_ptr<T>> all_;
  std::vector<T*> free_;
};

template <class Key, class Value>
class InFlightMap {
 public:
  void insert(const Key* key, Value* value) {
    for (auto& e : entries_)
      if (e.first == key) {
        e.second = value;
        return;
      }
    entries_.emplace_back(key, value);
  }
  // The value of `key`; std::out_of_range if it has none (a protocol error).
  Value* at(const Key* key) const {
    for (const auto& e : entries_)
      if (e.first == key) return e.second;
    throw std::out_of_range("no transaction in flight for this payload");
  }
  bool contains(const Key* key) const {
    for (const auto& e : entries_)
      if (e.first == key) return true;
    return false;
  }
  // Removes `key` and returns its value (std::out_of_range if absent).
  Value* take(const Key* key) {
    for (auto& e : entries_)
      if (e.first == key) {
        Value* v = e.second;
        e = entries_.back();
        entries_.pop_back();
        return v;
      }
    throw std::out_of_range("no transaction in flight for this payload");
  }
  size_t size() const { return entries_.size(); }

 private:
  std::vector<std::pair<const Key*, Value*>> entries_;
};

// The same map holding the records themselves (a checker's or a master's
// per-transaction state) rather than pointers to them.
template <class Key, class Value>
class InFlightRecords {
 public:
  Value* find(const Key* key) {
    for (auto& entry : entries_)
      if (entry.first == key) return &entry.second;
    return nullptr;
  }
  Value& find_or_add(const Key* key) {
    if (Value* found = find(key)) return *found;
    entries_.emplace_back(key, Value());
    return entries_.back().second;
  }
  void add(const Key* key, Value value) { entries_.emplace_back(key, std::move(value)); }
  // Removes `key`'s record into `*out` (when given); false if it has none.
  bool remove(const Key* key, Value* out = nullptr) {
    for (size_t i = 0; i < entries_.size(); ++i) {
      if (entries_[i].first != key) continue;
      if (out) *out = std::move(entries_[i].second);
      if (i + 1 != entries_.size()) entries_[i] = std::move(entries_.back());
      entries_.pop_back();
      return true;
    }
    return false;
  }
  size_t size() const { return entries_.size(); }

 private:
  std::vector<std::pair<const Key*, Value>> entries_;
};

}  // namespace vp
