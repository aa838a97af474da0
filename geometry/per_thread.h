#pragma once
// A value each thread has one of, made on the thread's first use and never destroyed.
//
// A plain `thread_local` with a destructor is registered with the C library on each thread's first
// use, and that registration takes the dynamic linker's lock. povtrace loads its image module (and
// OpenImageIO's ~260 libraries) on a thread of its own while the scene is parsed and traced, holding
// that lock for a third of a second on an idle machine and for seconds on a busy one; every worker's
// first ray would wait for it. A thread_local pointer needs no registration. The values live as
// long as the process: render threads are a fixed pool, so there is one per core.

namespace povtrace {

// A value alone on its cache lines. Each thread's scratch is written on every ray; two threads' small
// values side by side on the heap would share a line, and each write would take it from the other
// core (false sharing: it made two threads slower than one on CSG).
template <typename T>
struct alignas(64) OwnCacheLines {
    T value{};
};

// One T per thread for each distinct Tag (so two uses of the same T do not share).
template <typename T, typename Tag = T>
T& perThread() {
    thread_local T* value = nullptr;
    if (!value) value = &(new OwnCacheLines<T>())->value;
    return *value;
}

}  // namespace povtrace
