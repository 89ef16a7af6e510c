// Deliberately allocates: the allocator check must reject this object, which
// shows the check can fail (see CMakeLists.txt, WILL_FAIL).
#include <cstdlib>
#include <new>

extern "C" void* mpso_allocator_canary(std::size_t n);
extern "C" void* mpso_allocator_canary(std::size_t n) { return n > 4U ? std::malloc(n) : new int(1); }
