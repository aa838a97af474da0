#pragma once
// A value that copies of it share until one of them is changed, as POV-Ray shares a texture among the
// objects that use it. For the large parts of the scene model that are copied far more often than
// changed: a scene that places a declared object a thousand times holds its texture once, not a
// thousand 2 KB copies.
//
// Reading is through * and ->; changing is through edit(), which first gives this copy a value of its
// own if another copy shares it. Only the parser changes values, on one thread; the renderer reads.

#include <memory>
#include <utility>

namespace povtrace {

template <typename T>
class CopyOnWrite {
public:
    // Every default-made copy shares one default value.
    CopyOnWrite() : value_(defaultValue()) {}
    CopyOnWrite(T value) : value_(std::make_shared<T>(std::move(value))) {}
    CopyOnWrite& operator=(T value) {
        value_ = std::make_shared<T>(std::move(value));
        return *this;
    }

    const T& operator*() const { return *value_; }
    const T* operator->() const { return value_.get(); }

    T& edit() {
        if (value_.use_count() != 1) value_ = std::make_shared<T>(*value_);
        return *value_;
    }

private:
    static const std::shared_ptr<T>& defaultValue() {
        static const std::shared_ptr<T> value = std::make_shared<T>();
        return value;
    }

    std::shared_ptr<T> value_;
};

}  // namespace povtrace
