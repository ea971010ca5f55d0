// The project's single tinygltf implementation, compiled with Draco decoding enabled.
// Debian's prebuilt libtinygltf is built without Draco (docs/index.md, toolchain notes), so nothing
// in Ringside links TinyGLTF::TinyGLTF; everything that reads glTF links ringside_tinygltf, whose
// PUBLIC compile definitions (runtime/CMakeLists.txt) keep every includer's view of the header equal.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
