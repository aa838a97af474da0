#pragma once
// A list that keeps its first N elements inside itself and only goes to the heap beyond them. The
// tracer makes a few short lists for every surface a ray hits (a texture's layers, their reflections,
// each light's colour after the shadow test); as std::vectors they were a third of its calls to malloc.

#include <array>
#include <cstddef>
#include <vector>

namespace povtrace {

template <typename T, std::size_t N>
class SmallVector {
public:
    SmallVector() = default;
    SmallVector(std::size_t count, const T& value) {
        if (count > N) spilled_.assign(count, value);
        else inline_.fill(value);
        size_ = count;
    }

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }

    void push_back(const T& value) {
        if (size_ < N) {
            inline_[size_++] = value;
            return;
        }
        if (size_ == N) spilled_.assign(inline_.begin(), inline_.end());
        spilled_.push_back(value);
        ++size_;
    }

    T* begin() { return size_ > N ? spilled_.data() : inline_.data(); }
    T* end() { return begin() + size_; }
    const T* begin() const { return size_ > N ? spilled_.data() : inline_.data(); }
    const T* end() const { return begin() + size_; }
    T& operator[](std::size_t i) { return begin()[i]; }
    const T& operator[](std::size_t i) const { return begin()[i]; }
    const T& front() const { return *begin(); }

private:
    std::array<T, N> inline_{};
    std::vector<T> spilled_;  // all of the elements, once there are more than N
    std::size_t size_ = 0;
};

}  // namespace povtrace
