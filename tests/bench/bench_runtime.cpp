// The runtime's hot paths on real data: whole-skeleton pose sampling plus local-to-model for the
// 21-joint Boxing_Toes take (the full take at full rate, as ozz-animation is measured on it:
// sequential 100 Hz playback, and random seeks), the same for the bout's simplified clips, CPU
// skinning of the finest LOD, the take simplified at 1 mm with LINEAR and with CUBICSPLINE keys, the Actionset choice, an aimed punch's step and a flinching one. Run: build/bin/ringside_bench_runtime
// (docs/runtime.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "ringside/anim/actor.hpp"
#include "ringside/assets/bout_asset.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/pack/pack.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/motion/simplify.hpp"
#include "ringside/sim/bout.hpp"
#include "ringside/skin/skinning.hpp"
#include "shipped_tree.hpp"

using namespace ringside;
using namespace ringside::anim;

namespace {

const AnimationSet& take_set() {
  static const AnimationSet s = [] {
    auto bvh = pipeline::read_bvh(RINGSIDE_TAKES_DIR "/Boxing_Toes.bvh");
    if (!bvh) std::abort();
    auto take = pipeline::ingest_bvh(bvh.value(), {});
    const auto bytes = pipeline::write_take_glb(take.value());
    auto set = assets::load_animation_set_memory({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, "take");
    if (!set) std::abort();
    return std::move(set).value();
  }();
  return s;
}

const assets::BoutAsset& bout() {
  static const assets::BoutAsset b = [] {
    const char* env = std::getenv("RINGSIDE_BOUT");
    if (env) {
      auto a = assets::load_bout(env);
      if (a) return std::move(a).value();
    }
    pipeline::PackOptions o;
    o.repertoire = RINGSIDE_SOURCE_DIR "/annotations/repertoire.xml";
    auto bytes = pipeline::pack_bout(o);
    if (!bytes) std::abort();
    auto a = assets::load_bout_memory({reinterpret_cast<const char*>(bytes->data()), bytes->size()}, "bout");
    if (!a) std::abort();
    return std::move(a).value();
  }();
  return b;
}

void sample_and_model(benchmark::State& state, const AnimationSet& set, bool random) {
  std::vector<Transform> local(set.skeleton.size());
  std::vector<Float4x4> model(set.skeleton.size());
  size_t clip_index = 0;
  SamplingCursor cursor;
  cursor.reset(set.clips[0]);
  // Random seeks: times drawn beforehand (so the generator is not timed), fractions of the duration.
  std::mt19937 g(1);
  std::vector<float> seeks(4096);
  for (auto& x : seeks) x = std::uniform_real_distribution<float>(0, 1)(g);
  size_t next_seek = 0;
  float t = 0;
  for (auto _ : state) {
    const Clip& clip = set.clips[clip_index];
    if (random) t = seeks[next_seek++ & 4095] * clip.duration;
    SampleJob s{&set.skeleton, &clip, t, Wrap::Clamp, random ? nullptr : &cursor, local};
    (void)s.run();
    LocalToModelJob l{&set.skeleton, local, {}, model};
    (void)l.run();
    benchmark::DoNotOptimize(model.data());
    if (!random) {
      t += 0.01f;
      if (t > clip.duration) {
        t = 0;
        clip_index = (clip_index + 1) % set.clips.size();
        cursor.reset(set.clips[clip_index]);
      }
    }
  }
  state.counters["joints"] = static_cast<double>(set.skeleton.size());
  state.SetItemsProcessed(state.iterations());
}

void BM_TakeSequential(benchmark::State& s) { sample_and_model(s, take_set(), false); }
void BM_TakeRandomSeek(benchmark::State& s) { sample_and_model(s, take_set(), true); }
void BM_BoutClipsSequential(benchmark::State& s) { sample_and_model(s, *bout().performers[0].animation, false); }
void BM_BoutClipsRandomSeek(benchmark::State& s) { sample_and_model(s, *bout().performers[0].animation, true); }
BENCHMARK(BM_TakeSequential);
BENCHMARK(BM_TakeRandomSeek);

// simplify --cubic's runtime cost: a take simplified at 1 mm (float32 values) with LINEAR keys and
// with CUBICSPLINE allowed, each written to glTF and loaded by the runtime's loader, sampled the same
// way as above. Boxing_Toes (jittery capture: 9 of its 22 tracks take cubic keys) and 01_01 (25 of
// 32). The ratio of each pair is docs/simplify.md's "runtime sampling cost".
AnimationSet simplified(const char* file, bool cubic) {
  auto bvh = pipeline::read_bvh(std::string(RINGSIDE_TAKES_DIR "/") + file);
  if (!bvh) std::abort();
  auto take = pipeline::ingest_bvh(bvh.value(), {});
  pipeline::SimplifyOptions o;
  o.tolerance_m = 0.001;
  o.cubic = cubic;
  auto r = pipeline::simplify_animation(take.value(), take->animations[0], o);
  if (!r) std::abort();
  take->animations[0] = r->animation;
  const auto bytes = pipeline::write_take_glb(take.value());
  auto set = assets::load_animation_set_memory({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, "take");
  if (!set) std::abort();
  return std::move(set).value();
}
const AnimationSet& boxing_1mm(bool cubic) {
  static const AnimationSet linear = simplified("Boxing_Toes.bvh", false), cubic_set = simplified("Boxing_Toes.bvh", true);
  return cubic ? cubic_set : linear;
}
const AnimationSet& walk_1mm(bool cubic) {
  static const AnimationSet linear = simplified("01_01.bvh", false), cubic_set = simplified("01_01.bvh", true);
  return cubic ? cubic_set : linear;
}
void BM_Simplified1mmLinearSequential(benchmark::State& s) { sample_and_model(s, boxing_1mm(false), false); }
void BM_Simplified1mmCubicSequential(benchmark::State& s) { sample_and_model(s, boxing_1mm(true), false); }
void BM_Simplified1mmLinearRandomSeek(benchmark::State& s) { sample_and_model(s, boxing_1mm(false), true); }
void BM_Simplified1mmCubicRandomSeek(benchmark::State& s) { sample_and_model(s, boxing_1mm(true), true); }
void BM_Simplified1mm0101LinearSequential(benchmark::State& s) { sample_and_model(s, walk_1mm(false), false); }
void BM_Simplified1mm0101CubicSequential(benchmark::State& s) { sample_and_model(s, walk_1mm(true), false); }
void BM_Simplified1mm0101LinearRandomSeek(benchmark::State& s) { sample_and_model(s, walk_1mm(false), true); }
void BM_Simplified1mm0101CubicRandomSeek(benchmark::State& s) { sample_and_model(s, walk_1mm(true), true); }
BENCHMARK(BM_Simplified1mmLinearSequential);
BENCHMARK(BM_Simplified1mmCubicSequential);
BENCHMARK(BM_Simplified1mmLinearRandomSeek);
BENCHMARK(BM_Simplified1mmCubicRandomSeek);
BENCHMARK(BM_Simplified1mm0101LinearSequential);
BENCHMARK(BM_Simplified1mm0101CubicSequential);
BENCHMARK(BM_Simplified1mm0101LinearRandomSeek);
BENCHMARK(BM_Simplified1mm0101CubicRandomSeek);
BENCHMARK(BM_BoutClipsSequential);
BENCHMARK(BM_BoutClipsRandomSeek);

void BM_Skinning(benchmark::State& state) {
  const auto& a = bout();
  const auto& lod = a.performers[0].mesh->lods[0];
  Actor actor = Actor::create(a.performers[0].animation).value();
  if (!actor.play(a.performers[0].animation->find_clip("jab_01"))) state.SkipWithError("no clip jab_01");
  actor.step(0.19f);
  std::vector<Float4x4> palette(a.performers[0].mesh->skin_joints.size());
  (void)skin::PaletteJob{actor.model(), a.performers[0].mesh->skin_joints, a.performers[0].mesh->inverse_bind, palette}.run();
  std::vector<float> op(lod.positions.size()), on(lod.normals.size());
  for (auto _ : state) {
    (void)skin::SkinningJob{palette, lod.positions, lod.normals, lod.joints, lod.weights, op, on}.run();
    benchmark::DoNotOptimize(op.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(lod.vertex_count()));  // vertices/s
}
BENCHMARK(BM_Skinning);

void BM_ActionsetChoice(benchmark::State& state) {
  const auto& set = *bout().performers[0].animation;
  const Actionset* jab = set.repertoire.find(ActionId::Jab);
  std::vector<float> attributes(attribute_count(), 0.5f);
  Rng rng;
  for (auto _ : state) benchmark::DoNotOptimize(choose_clip(*jab, attributes, rng, 0.02f));
  state.counters["clips"] = static_cast<double>(jab->clips.size());
}
BENCHMARK(BM_ActionsetChoice);

// An actor stepping at 100 Hz through a fixed action sequence, and per step (arg 1): 0 nothing else
// (what a headless bout pays between queries), 1 the seven body parts' world transforms, 2 the full
// pose and model matrices (what a viewer needs), 3 the head alone (gaze), 4 one fist (a hit test's
// striker), 5 head, chest and pelvis (a hit test's targets). Arg 0: 0 crossfade, 1 inertialization,
// 2 cut (no blending: the sampling alone).
void BM_ActorStep(benchmark::State& state) {
  ActorOptions o;
  o.transition = state.range(0) == 2 ? TransitionMode::Cut : state.range(0) ? TransitionMode::Inertialize : TransitionMode::Crossfade;
  Actor actor = Actor::create(bout().performers[0].animation, o).value();
  const ActionId actions[] = {ActionId::Jab, ActionId::StepBack, ActionId::TurnLeftSmall, ActionId::Cross, ActionId::StepForward};
  const int query = static_cast<int>(state.range(1));
  int i = 0;
  for (auto _ : state) {
    if (actor.idle() && !actor.perform(actions[i++ % 5])) state.SkipWithError("an action without an Actionset");
    actor.step(0.01f);
    switch (query) {
      case 1: benchmark::DoNotOptimize(actor.body_parts()); break;
      case 2: benchmark::DoNotOptimize(actor.model().data()); break;
      case 3: benchmark::DoNotOptimize(actor.world(BodyPart::Head)); break;
      case 4: benchmark::DoNotOptimize(actor.world(BodyPart::RightFist)); break;
      case 5:
        for (BodyPart p : {BodyPart::Head, BodyPart::Chest, BodyPart::Pelvis}) benchmark::DoNotOptimize(actor.world(p));
        break;
      default: break;
    }
  }
  const char* labels[] = {"step only", "step + 7 body parts", "step + full pose + model", "step + head",
                          "step + right fist", "step + head, chest, pelvis"};
  state.SetLabel(labels[query]);
}
BENCHMARK(BM_ActorStep)->ArgsProduct({{0, 1, 2}, {0, 1, 2, 3, 4, 5}});

// Punches thrown back to back at 100 Hz, each step followed by the striking fist's world position
// (a hit test's striker): arg 0 unaimed, 1 aimed at a target that moves every step (aim() called
// every step before the impact, as a bout tracking its opponent's head would), so the ratio is the
// aim's cost: its arm IK and trunk yaw, and the re-evaluation of the chain it bends.
void BM_ActorAimedStep(benchmark::State& state) {
  Actor actor = Actor::create(bout().performers[0].animation).value();
  const ActionId punches[] = {ActionId::Jab, ActionId::Cross, ActionId::Hook, ActionId::Uppercut};
  const bool aimed = state.range(0) != 0;
  int i = 0, step = 0;
  long aimed_steps = 0;
  for (auto _ : state) {
    if (actor.idle() || actor.impact_time() < 0) (void)actor.perform(punches[i++ % 4], QueueMode::Replace);
    if (aimed && actor.impact_time() > actor.time()) {
      const Placement p = actor.placement();
      const Float3 head{0.08f * std::sin(0.05f * step), 1.45f, 0.55f};  // ahead of him, swaying
      (void)actor.aim(Float3{p.x, 0, p.z} + rotate(yaw_rotation(p.yaw), head));
    }
    actor.step(0.01f);
    aimed_steps += actor.aiming();
    ++step;
    benchmark::DoNotOptimize(actor.striking_fist());
  }
  state.counters["aimed_share"] = benchmark::Counter(static_cast<double>(aimed_steps) / std::max(step, 1));
  state.SetLabel(aimed ? "step + aim + striking fist" : "step + striking fist");
}
BENCHMARK(BM_ActorAimedStep)->Arg(0)->Arg(1);

// Light hits layered on the clips at 100 Hz, each step followed by the head, chest and pelvis (a hit
// test's targets) and one fist: arg 0 no layer (the baseline), 1 a flinch every 0.15 s (head and
// body in turn, so two or three are always under way), 2 the same and a slip asked every step, 3
// the same and a guard asked every step (both arms' IK): the ratios are the layers' cost.
void BM_ActorReactingStep(benchmark::State& state) {
  Actor actor = Actor::create(bout().performers[0].animation).value();
  const ActionId actions[] = {ActionId::Guard, ActionId::StepBack, ActionId::Jab, ActionId::StepForward};
  const int layers = static_cast<int>(state.range(0));
  int i = 0, step = 0;
  long flinching = 0;
  for (auto _ : state) {
    if (actor.idle()) (void)actor.perform(actions[i++ % 4]);
    const Placement p = actor.placement();
    const Quat facing = yaw_rotation(p.yaw);
    if (layers >= 1 && step % 15 == 0)
      (void)actor.flinch(rotate(facing, {0.3f * std::sin(0.1f * step), 0, -1}), 0.7f, step % 30 ? FlinchPart::Head : FlinchPart::Body);
    if (layers >= 2) (void)actor.slip(rotate(facing, {1, 0, 0}), 0.1f);
    if (layers >= 3) (void)actor.guard_to(Float3{p.x, 0, p.z} + rotate(facing, {0.05f * std::sin(0.05f * step), 1.45f, 0.35f}));
    actor.step(0.01f);
    flinching += actor.flinches() > 0;
    ++step;
    for (BodyPart b : {BodyPart::Head, BodyPart::Chest, BodyPart::Pelvis, BodyPart::RightFist}) benchmark::DoNotOptimize(actor.world(b));
  }
  state.counters["flinching_share"] = benchmark::Counter(static_cast<double>(flinching) / std::max(step, 1));
  const char* labels[] = {"step + 4 parts", "step + flinches + 4 parts", "step + flinches + slip + 4 parts",
                          "step + flinches + slip + guard + 4 parts"};
  state.SetLabel(labels[layers]);
}
BENCHMARK(BM_ActorReactingStep)->DenseRange(0, 3);

// One bout of three 3-minute rounds at 100 Hz (two default boxers, the reconstructed tree, seeded):
// arg 0 as a headless bout queries (perception at decisions, hit tests in impact windows), arg 1
// with both boxers' full poses and model matrices every step (what drawing them costs on top);
// the second argument 0 turns the runtime foot locking off (its cost is the ratio).
void BM_Bout(benchmark::State& state) {
  behaviour::BoxerProfile red, blue;
  blue.style = 0.9f, blue.strength = 0.9f, blue.skill = 0.5f;
  const auto tree = ringside_test::shipped_tree();
  std::uint64_t seed = 1;
  long steps = 0;
  const auto& asset = bout();  // packed once, outside the timing
  for (auto _ : state) {
    sim::BoutConfig cfg;
    cfg.seed = seed++;
    cfg.foot_locking = state.range(1) != 0;
    auto b = sim::Bout::create(asset.performers[0].animation, red, blue, tree, cfg).value();
    while (!b.finished()) {
      b.step();
      ++steps;
      if (state.range(0)) {
        benchmark::DoNotOptimize(b.boxer(0).actor().model().data());
        benchmark::DoNotOptimize(b.boxer(1).actor().model().data());
      }
    }
  }
  state.counters["steps"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
  state.counters["boxer_step_s"] = benchmark::Counter(static_cast<double>(steps) * 2, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(state.range(0) ? "with full poses every step" : "headless") +
                 (state.range(1) ? ", feet locked" : ", no foot locking"));
}
BENCHMARK(BM_Bout)->ArgsProduct({{0, 1}, {1, 0}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
