// Fuzz entry points beside the parsers: each takes arbitrary bytes and must return without crashing,
// hanging or leaking, whatever the input. Built for libFuzzer with RINGSIDE_BUILD_FUZZ (clang), and
// always run over seeded mutations of the test data by fuzz_smoke (tests/fuzz/fuzz_smoke.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace ringside::fuzz {
void bvh(const std::uint8_t* data, std::size_t size);   // parse_bvh, then ingest_bvh when it parses
// parse_asf on the bytes before the first NUL, parse_amc against it on those after, then ingest
void asf(const std::uint8_t* data, std::size_t size);
void gltf(const std::uint8_t* data, std::size_t size);  // read_take_gltf_memory
void xml(const std::uint8_t* data, std::size_t size);   // XmlDocument::parse + schema + readers
void bout(const std::uint8_t* data, std::size_t size);  // assets::load_bout_memory, then an actor steps
void mesh(const std::uint8_t* data, std::size_t size);  // read_mesh_file (OpenMesh: OBJ, PLY, OFF, STL)
void numbers(const std::uint8_t* data, std::size_t size);  // number options and values: CLI11 + our checks
// `sim merge` (simreport::merge_shards_streamed, as the CLI runs it) of two shards: the bytes before
// the first NUL and those after (no NUL: the one shard alone), as files under /dev/shm
void merge(const std::uint8_t* data, std::size_t size);
// The sim's annotation loaders, path-based: the bytes go to a file under /dev/shm (or /tmp) first.
void profile(const std::uint8_t* data, std::size_t size);  // simreport::load_profile
void tree(const std::uint8_t* data, std::size_t size);     // simreport::load_tree
void tuning(const std::uint8_t* data, std::size_t size);   // simreport::load_tuning
}  // namespace ringside::fuzz
