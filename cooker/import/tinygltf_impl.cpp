// The one translation unit that holds tinygltf's implementation, with Draco
// support (Debian's libtinygltf.so is built without it) and stb for images.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_ENABLE_DRACO
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <tiny_gltf.h>
