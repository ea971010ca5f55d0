#include "fuzz_targets.hpp"

#include <string>
#include <string_view>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/pipeline/annotations.hpp"
#include "ringside/pipeline/bvh.hpp"
#include "ringside/pipeline/ingest.hpp"
#include "ringside/pipeline/take_gltf.hpp"

namespace ringside::fuzz {

using namespace ringside::pipeline;

void bvh(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto parsed = parse_bvh(text, "fuzz.bvh");
  if (!parsed) return;
  // Keep ingest's work bounded: the reader accepts up to 1e8 frames of data that is really there.
  if (parsed->joints.size() > 512 || parsed->motion.size() > (1u << 22)) return;
  IngestOptions opt;
  opt.units.metres_per_unit = 0.01;  // skip unit detection failures: exercise the conversion
  opt.units.name = "cm";
  (void)ingest_bvh(parsed.value(), opt);
  (void)ingest_bvh(parsed.value(), {});
}

void gltf(const std::uint8_t* data, std::size_t size) {
  (void)read_take_gltf_memory(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.glb");
}

void bout(const std::uint8_t* data, std::size_t size) {
  // The runtime's loader, then a few frames of an actor over whatever loaded.
  auto asset = assets::load_bout_memory(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.glb");
  if (!asset) return;
  auto actor = assets::make_actor(asset.value());
  if (!actor) return;
  for (int i = 0; i < 5; ++i) {
    actor->step(0.05f);
    (void)actor->world(anim::BodyPart::RightFist);
  }
  (void)actor->model();
}

void xml(const std::uint8_t* data, std::size_t size) {
  auto doc = XmlDocument::parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz.xml");
  if (!doc.root()) return;
  const std::string kind = xml_name(doc.root());
  std::vector<Diagnostic> findings;
  doc.validate(schema_for(kind), "fuzz", findings);
  if (!findings.empty()) return;
  if (kind == "repertoire") (void)read_repertoire(doc);
  else if (kind == "profile") (void)read_profile(doc);
  else if (kind == "intentionTree") (void)read_intention_tree(doc);
  else if (kind == "takes") (void)read_manifest(doc);
}

}  // namespace ringside::fuzz
