// tinygltf's implementation, once for the engine (Debian's libtinygltf-dev is header-only).
#define TINYGLTF_IMPLEMENTATION
#include "tinygltf.hpp"
