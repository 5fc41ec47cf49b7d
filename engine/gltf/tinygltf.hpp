// tinygltf as the engine compiles it (tinygltf.cpp holds its implementation): no images, so
// neither stb_image nor file access for them. Tests that read a .glb back include this too.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
