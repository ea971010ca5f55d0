// The project's single tinygltf implementation. Nothing in Ringside links Debian's prebuilt
// libtinygltf; everything that reads glTF links ringside_tinygltf, whose PUBLIC compile definitions
// (runtime/CMakeLists.txt) keep every includer's view of the header equal, and loads through
// gltf_load.hpp, which decodes KHR_draco_mesh_compression itself (tinygltf's decoder trusts the
// indices the extension names: docs/reliability.md).
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
