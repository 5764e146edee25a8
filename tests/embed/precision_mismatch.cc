// Must NOT compile: a host translation unit with the other Bullet precision than towsim's.
// The ctest precision_mismatch_fails_to_build builds it and expects the check's message from
// engine/bullet_precision.h (docs/embedding.md).
#if TOWSIM_BULLET_DOUBLE
#undef BT_USE_DOUBLE_PRECISION
#else
#define BT_USE_DOUBLE_PRECISION
#endif
#include "towsim/engine/adapters.h"

int main() { return 0; }
