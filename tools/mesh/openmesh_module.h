/* The C interface of the OpenMesh module, libringside_openmesh.so (openmesh_module.cpp), which
 * mesh_ops.cpp opens on first use: OpenMesh and the shared C++ library it needs are loaded only by
 * the commands that build or read a mesh, not at every command's start (docs/ingest.md, "Start-up").
 * Plain C types only, so the module and the executable need not share a C++ runtime; each call
 * returns 0, or non-zero with a message in `error`. */
#pragma once

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RINGSIDE_OPENMESH_ABI 1

typedef struct RsMeshIn {
  const double* xyz;          /* vertices, x y z each */
  size_t vertex_count;
  const uint32_t* triangles;  /* three vertex indices each */
  size_t triangle_count;
  const int* labels;          /* per triangle, or NULL */
} RsMeshIn;

/* A mesh the module builds, handed over vertex by vertex and face by face, in order. */
typedef struct RsMeshOut {
  void* context;
  void (*vertex)(void* context, double x, double y, double z);
  void (*face)(void* context, uint32_t a, uint32_t b, uint32_t c, int label);
} RsMeshOut;

typedef struct RsMeshCounts {
  size_t rejected_faces, boundary_edges, unreferenced_vertices, nonmanifold_vertices;
} RsMeshCounts;

typedef int (*RsOpenMeshAbi)(void);
typedef int (*RsOpenMeshCheck)(const RsMeshIn* mesh, RsMeshCounts* counts, char* error, size_t error_size);
typedef int (*RsOpenMeshDecimate)(const RsMeshIn* mesh, size_t target_faces, const RsMeshOut* out, char* error,
                                  size_t error_size);
typedef int (*RsOpenMeshNormals)(const RsMeshIn* mesh, double* xyz_out, char* error, size_t error_size);
typedef int (*RsOpenMeshRead)(const char* path, const RsMeshOut* out, char* error, size_t error_size);

int ringside_openmesh_abi(void);
int ringside_openmesh_check(const RsMeshIn* mesh, RsMeshCounts* counts, char* error, size_t error_size);
int ringside_openmesh_decimate(const RsMeshIn* mesh, size_t target_faces, const RsMeshOut* out, char* error,
                               size_t error_size);
int ringside_openmesh_normals(const RsMeshIn* mesh, double* xyz_out, char* error, size_t error_size);
int ringside_openmesh_read(const char* path, const RsMeshOut* out, char* error, size_t error_size);

#ifdef __cplusplus
}
#endif
