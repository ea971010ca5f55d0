// The runtime animation core against independent references: the pipeline's double-precision
// sampler and forward kinematics, a direct slerp, a straightforward skinning loop.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "ringside/anim/actor.hpp"
#include "ringside/assets/bout_asset.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/motion/clean.hpp"
#include "ringside/anim/foot_lock.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/pack/pack.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/motion/segment.hpp"
#include "ringside/motion/simplify.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/skin/skinning.hpp"
#include "test_support.hpp"
#include "runtime_checks.hpp"
#include "transition_metric.hpp"

using namespace ringside;
using namespace ringside::anim;

namespace {

// The default repertoire's clips: cut (full rate) and simplified at 0.25 mm as the pack does.
struct Clips {
  pipeline::Take take, cut, simplified;
  std::shared_ptr<const AnimationSet> set;  // runtime view of `simplified`
};

const Clips& clips() {
  static const Clips c = [] {
    Clips x;
    auto bvh = pipeline::read_bvh(take_path("Boxing_Toes.bvh"));
    auto text = pipeline::read_file(take_path("Boxing_Toes.bvh"));
    pipeline::IngestOptions io;
    io.source_sha256 = pipeline::sha256_hex(text.value());
    x.take = std::move(pipeline::ingest_bvh(bvh.value(), io)).value();
    const std::string rp = source_path("annotations/repertoire.xml");
    auto doc = pipeline::XmlDocument::parse(pipeline::read_file(rp).value(), rp);
    const auto rep = pipeline::read_repertoire(doc);
    const auto manifest = pipeline::load_manifest(rep.manifest_path()).value();
    // Cleaned as the manifest says, as pack does.
    if (const auto* mt = manifest.find("boxing_toes"); mt && mt->clean.present) {
      pipeline::CleanOptions co = pipeline::clean_options(mt->clean);
      co.repertoire = &rep;
      co.take_id = mt->id;
      x.take = std::move(pipeline::clean_take(x.take, co)).value();
    }
    x.cut = std::move(pipeline::segment_take(x.take, rep, manifest)).value();
    x.simplified = x.cut;
    pipeline::SimplifyOptions so;
    so.quantize = true;
    for (auto& a : x.simplified.animations) {
      auto extras = a.extras;
      a = std::move(pipeline::simplify_animation(x.cut, a, so).value().animation);
      a.extras = extras;
    }
    const auto bytes = pipeline::write_take_glb(x.simplified);
    x.set = std::make_shared<const AnimationSet>(
        std::move(assets::load_animation_set_memory({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, "clips")).value());
    return x;
  }();
  return c;
}

// An actor over the default repertoire's clips.
Actor make_actor(const ActorOptions& o = {}) {
  auto a = Actor::create(clips().set, o);
  EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().format());
  return std::move(a).value();
}

glm::dquat dq(Quat q) { return glm::dquat(q.w, q.x, q.y, q.z); }

// Double-precision slerp the textbook way.
glm::dquat ref_slerp(glm::dquat a, glm::dquat b, double t) {
  double d = glm::dot(a, b);
  if (d < 0) b = -b, d = -d;
  const double th = std::acos(std::min(1.0, d));
  if (th < 1e-12) return a;
  return (a * std::sin((1 - t) * th) + b * std::sin(t * th)) / std::sin(th);
}

double qdist(Quat a, glm::dquat b) {
  const glm::dquat q = dq(a);
  const double s = glm::dot(q, b) < 0 ? -1 : 1;
  return std::max({std::abs(q.x - s * b.x), std::abs(q.y - s * b.y), std::abs(q.z - s * b.z), std::abs(q.w - s * b.w)});
}

}  // namespace

TEST(RuntimeSampling, KeysMidpointsClampLoopAndCursor) {
  Skeleton sk;
  sk.names = {"root", "arm"};
  sk.parents = {-1, 0};
  sk.rest = {Transform{}, Transform{{0, 1, 0}, {}}};
  sk.end_site = {0, 0};
  Clip c;
  c.duration = 1.0f;
  const glm::dquat k0 = glm::angleAxis(0.0, glm::dvec3(0, 1, 0)), k1 = glm::angleAxis(0.6, glm::dvec3(0, 1, 0)),
                   k2 = glm::angleAxis(0.9, glm::normalize(glm::dvec3(1, 1, 0)));
  const glm::dquat keys[3] = {k0, k1, k2};
  const float times[3] = {0.0f, 0.4f, 1.0f};
  Track rot{1, true, 0, 3, 0};
  Track tr{0, false, 3, 2, 12};
  c.times = {0.0f, 0.4f, 1.0f, 0.0f, 1.0f};
  for (const auto& q : keys) c.values.insert(c.values.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
  c.values.insert(c.values.end(), {0, 0, 0, 2, 0, -1});
  c.tracks = {rot, tr};
  c.build_index();
  std::vector<Transform> out(2);
  SampleJob job{&sk, &c, 0, Wrap::Clamp, nullptr, out};
  for (int k = 0; k < 3; ++k) {
    job.time = times[k];
    ASSERT_TRUE(job.run());
    EXPECT_LT(qdist(out[1].rotation, keys[k]), 1e-6) << "key " << k;
  }
  job.time = 0.2f;
  ASSERT_TRUE(job.run());
  EXPECT_LT(qdist(out[1].rotation, ref_slerp(k0, k1, 0.5)), 1e-6);
  job.time = 0.7f;
  ASSERT_TRUE(job.run());
  EXPECT_LT(qdist(out[1].rotation, ref_slerp(k1, k2, 0.5)), 1e-6);
  EXPECT_NEAR(out[0].translation.x, 1.4f, 1e-6);
  EXPECT_NEAR(out[0].translation.z, -0.7f, 1e-6);
  job.time = -1;
  ASSERT_TRUE(job.run());
  EXPECT_LT(qdist(out[1].rotation, k0), 1e-6);
  job.time = 5;
  ASSERT_TRUE(job.run());
  EXPECT_LT(qdist(out[1].rotation, k2), 1e-6);
  job.wrap = Wrap::Loop;
  job.time = 2.2f;  // = 0.2 looped
  ASSERT_TRUE(job.run());
  EXPECT_LT(qdist(out[1].rotation, ref_slerp(k0, k1, 0.5)), 1e-5);
  EXPECT_EQ(out[1].translation.y, 1.0f);  // untracked: the rest transform

  // Cursor: sequential, random and backwards access give identical results to no cursor.
  const AnimationSet& set = *clips().set;
  const Clip& jab = set.clips[set.find_clip("jab_01")];
  SamplingCursor cur;
  cur.reset(jab);
  std::vector<Transform> a(set.skeleton.size()), b(set.skeleton.size());
  std::mt19937 g(3);
  for (int i = 0; i < 400; ++i) {
    const float t = i < 200 ? i * 0.0025f : std::uniform_real_distribution<float>(-0.1f, jab.duration + 0.1f)(g);
    SampleJob with{&set.skeleton, &jab, t, Wrap::Clamp, &cur, a}, without{&set.skeleton, &jab, t, Wrap::Clamp, nullptr, b};
    ASSERT_TRUE(with.run());
    ASSERT_TRUE(without.run());
    for (size_t j = 0; j < a.size(); ++j) {
      ASSERT_EQ(std::memcmp(&a[j], &b[j], sizeof(Transform)), 0) << "t " << t << " node " << j;
    }
  }
}

TEST(RuntimeJobs, EveryInvalidInputIsRejected) {
  const AnimationSet& set = *clips().set;
  const Clip& clip = set.clips[0];
  std::vector<Transform> pose(set.skeleton.size());
  std::vector<Float4x4> model(set.skeleton.size());
  SampleJob ok{&set.skeleton, &clip, 0.1f, Wrap::Clamp, nullptr, pose};
  EXPECT_TRUE(ok.validate());
  auto s = ok;
  s.skeleton = nullptr;
  EXPECT_FALSE(s.run());
  s = ok, s.clip = nullptr;
  EXPECT_FALSE(s.run());
  s = ok, s.output = std::span<Transform>(pose.data(), pose.size() - 1);
  EXPECT_FALSE(s.run());
  s = ok, s.time = NAN;
  EXPECT_FALSE(s.run());
  SamplingCursor wrong;
  wrong.reset(set.clips[1]);
  s = ok, s.cursor = &wrong;
  EXPECT_FALSE(s.run());
  Skeleton tiny;
  tiny.names = {"a"}, tiny.parents = {-1}, tiny.rest = {Transform{}}, tiny.end_site = {0};
  s = ok, s.skeleton = &tiny;  // the clip's tracks animate nodes the skeleton lacks
  EXPECT_FALSE(s.run());
  Clip unindexed = clip;
  unindexed.indexed = false;  // build_index never ran
  s = ok, s.clip = &unindexed;
  EXPECT_FALSE(s.run());
  Clip keyless = clip;
  keyless.tracks[0].key_count = 0;
  keyless.build_index();
  s = ok, s.clip = &keyless;
  EXPECT_FALSE(s.run());

  LocalToModelJob l2m{&set.skeleton, pose, {}, model};
  EXPECT_TRUE(l2m.run());
  auto l = l2m;
  l.skeleton = nullptr;
  EXPECT_FALSE(l.run());
  l = l2m, l.output = std::span<Float4x4>(model.data(), 3);
  EXPECT_FALSE(l.run());
  l = l2m, l.local = std::span<const Transform>(pose.data(), 2);
  EXPECT_FALSE(l.run());
  Skeleton backwards = set.skeleton;
  backwards.parents[1] = 5;
  l = l2m, l.skeleton = &backwards;
  EXPECT_FALSE(l.run());

  std::vector<Transform> other(pose.size() - 1);
  EXPECT_FALSE((BlendJob{pose, other, 0.5f, pose}).run());
  EXPECT_FALSE((BlendJob{pose, pose, 1.5f, pose}).run());
  EXPECT_FALSE((BlendJob{pose, pose, NAN, pose}).run());
  EXPECT_TRUE((BlendJob{pose, pose, 0.5f, other.size() ? pose : pose}).run());

  std::vector<Float4x4> palette(2), ibm(2);
  std::vector<std::uint16_t> sj{0, 1};
  EXPECT_TRUE((skin::PaletteJob{model, sj, ibm, palette}).run());
  EXPECT_FALSE((skin::PaletteJob{model, sj, std::span<const Float4x4>(ibm.data(), 1), palette}).run());
  std::vector<std::uint16_t> far{0, 999};
  EXPECT_FALSE((skin::PaletteJob{model, far, ibm, palette}).run());
  std::vector<float> p{0, 0, 0, 1, 1, 1}, n{0, 1, 0, 0, 1, 0}, w{1, 0, 0, 0, 0.5f, 0.5f, 0, 0}, op(6), on(6);
  std::vector<std::uint16_t> j{0, 0, 0, 0, 0, 1, 0, 0};
  skin::SkinningJob sk{palette, p, n, j, w, op, on};
  EXPECT_TRUE(sk.run());
  auto k = sk;
  k.positions = std::span<const float>(p.data(), 5);
  EXPECT_FALSE(k.run());
  k = sk, k.normals = std::span<const float>(n.data(), 3);
  EXPECT_FALSE(k.run());
  k = sk, k.joints = std::span<const std::uint16_t>(j.data(), 4);
  EXPECT_FALSE(k.run());
  k = sk, k.weights = std::span<const float>(w.data(), 7);
  EXPECT_FALSE(k.run());
  k = sk, k.out_positions = std::span<float>(op.data(), 3);
  EXPECT_FALSE(k.run());
  std::vector<std::uint16_t> bad{0, 0, 0, 0, 7, 0, 0, 0};
  k = sk, k.joints = bad;
  EXPECT_FALSE(k.run());
}

TEST(RuntimeSampling, SimplifiedClipsMatchTheIngestedTakeWithinTheBudget) {
  const auto& c = clips();
  const AnimationSet& set = *c.set;
  std::vector<Transform> pose(set.skeleton.size());
  std::vector<Float4x4> model(pose.size());
  std::vector<pipeline::LocalTransform> local, world;
  double worst = 0;
  for (size_t a = 0; a < c.cut.animations.size(); ++a) {
    const auto& src = c.cut.animations[a];
    const Clip& clip = set.clips[set.find_clip(src.name)];
    SamplingCursor cur;
    cur.reset(clip);
    for (double t = 0; t <= src.duration() + 1e-9; t += 1.0 / c.take.frame_rate) {
      SampleJob job{&set.skeleton, &clip, float(t), Wrap::Clamp, &cur, pose};
      ASSERT_TRUE(job.run());
      ASSERT_TRUE((LocalToModelJob{&set.skeleton, pose, {}, model}).run());
      pipeline::sample_local_pose(c.cut, src, t, local);
      pipeline::local_to_world(c.cut, local, world);
      for (size_t j = 0; j < pose.size(); ++j) {
        const glm::dvec3 p(model[j].m[12], model[j].m[13], model[j].m[14]);
        worst = std::max(worst, glm::distance(p, world[j].translation));
      }
    }
  }
  EXPECT_LT(worst, 0.00025 + 0.00002) << "worst joint " << worst * 1000 << " mm";
}

TEST(RuntimeActor, LocomotionClipsChainWithoutARootJump) {
  const AnimationSet& set = *clips().set;
  std::vector<int> moves;
  for (size_t i = 0; i < set.clips.size(); ++i)
    if (set.clips[i].action.rfind("step_", 0) == 0 || set.clips[i].action.rfind("turn_", 0) == 0) moves.push_back(int(i));
  ASSERT_GE(moves.size(), 10u);
  double worst_ratio = 0;
  for (int a : moves)
    for (int b : moves) {
      ActorOptions o;
      o.transition = TransitionMode::Cut;
      Actor actor = make_actor(o);
      EXPECT_OK(actor.play(a));
      EXPECT_OK(actor.queue(b));
      std::vector<double> step_len;
      Float3 last = actor.pose()[set.root].translation;
      int seam = -1;
      for (int f = 0; f < 400 && (seam < 0 || f < seam + 5); ++f) {
        actor.step(0.01f);
        const Float3 now = actor.pose()[set.root].translation;
        step_len.push_back(std::hypot(now.x - last.x, now.z - last.z));
        last = now;
        for (const auto& e : actor.player().events())
          if (seam < 0 && e.type == ActorEventType::ActionFinished) seam = f;
      }
      ASSERT_GE(seam, 2) << set.clips[a].name << " -> " << set.clips[b].name;
      const double around = std::max({step_len[seam - 2], step_len[seam - 1], step_len[seam + 1], step_len[seam + 2], 0.002});
      worst_ratio = std::max(worst_ratio, step_len[seam] / around);
      ASSERT_LT(step_len[seam], 2.5 * around + 0.002) << set.clips[a].name << " -> " << set.clips[b].name << ": the root moves "
                                                     << step_len[seam] << " m in the seam frame";
    }
  RecordProperty("worst_seam_ratio", std::to_string(worst_ratio));
}

TEST(RuntimeRepertoire, SameSeedSameClipsAndActionsWithoutActionsetAreErrors) {
  const AnimationSet& set = *clips().set;
  const auto run = [&](std::uint64_t seed) {
    ActorOptions o;
    o.seed = seed;
    o.perturbation = 1.0f;  // large, so the seed matters
    Actor actor = make_actor(o);
    std::vector<int> chosen;
    const ActionId actions[] = {ActionId::Jab, ActionId::StepBack, ActionId::TurnLeftSmall, ActionId::Jab, ActionId::StepLeft};
    for (int i = 0; i < 40; ++i) {
      for (int guard = 0; !actor.idle() && guard < 1000; ++guard) actor.step(0.01f);
      EXPECT_EQ(actor.perform(actions[i % 5]).value(), PerformResult::Started);
      chosen.push_back(actor.clip());
    }
    return chosen;
  };
  EXPECT_EQ(run(42), run(42));
  EXPECT_NE(run(42), run(43));
  {
    auto without_jabs = std::make_shared<AnimationSet>(set);
    without_jabs->repertoire = Repertoire{};
    for (const auto& s : set.repertoire.sets())
      if (s.id != ActionId::Jab) without_jabs->repertoire.add(s);
    Actor actor = Actor::create(without_jabs).value();
    const int before = actor.clip();
    EXPECT_FALSE(actor.perform(ActionId::Jab).ok());
    EXPECT_EQ(actor.clip(), before);
  }
  // The attribute state steers the choice: fully tired, the jab is the clip weighed most tired.
  Actor actor = make_actor();
  EXPECT_FALSE(actor.set_attribute(attribute_count(), 1.0f).ok());
  ASSERT_OK(actor.set_attribute(attribute_index("tired"), 1.0f));
  const Actionset& jabs = *set.repertoire.find(ActionId::Jab);
  const int tired = attribute_index("tired");
  int most_tired = jabs.clips[0];
  float best = -1;
  for (size_t c = 0; c < jabs.clips.size(); ++c)
    if (jabs.weights[c * attribute_count() + tired] > best) best = jabs.weights[c * attribute_count() + tired], most_tired = jabs.clips[c];
  for (int guard = 0; !actor.idle() && guard < 1000; ++guard) actor.step(0.01f);
  ASSERT_EQ(actor.perform(ActionId::Jab).value(), PerformResult::Started);
  EXPECT_EQ(actor.clip(), most_tired) << set.clips[actor.clip()].name;
}

TEST(RuntimeActor, TurnsAreInterruptedOnlyOnTheTenthSecondGrid) {
  const AnimationSet& set = *clips().set;
  ActorOptions o;
  o.transition = TransitionMode::Cut;
  const int turn = set.find_clip("turn_left_small_01"), jab = set.find_clip("jab_01");
  ASSERT_GE(turn, 0);
  ASSERT_GE(jab, 0);
  for (float dt : {0.01f, 0.004f, 0.033f}) {
    Actor actor = make_actor(o);
    EXPECT_OK(actor.play(turn));
    for (int guard = 0; guard < 1000 && actor.time() < 0.23f; ++guard) actor.step(dt);
    const float asked = actor.time();
    EXPECT_EQ(actor.perform(ActionId::Jab).value(), PerformResult::Queued);
    float before = actor.time();
    for (int guard = 0; guard < 1000 && set.clips[actor.clip()].action == "turn_left_small"; ++guard) {
      before = actor.time();
      actor.step(dt);
    }
    // The switch happened at the first 0.1 s mark after the request: the new clip has run for
    // exactly (time before the step + dt) - mark.
    const float mark = std::ceil(asked / 0.1f - 1e-4f) * 0.1f;
    EXPECT_NEAR(before + dt - mark, actor.time(), 1e-4) << "dt " << dt;
    EXPECT_LE(before, mark + 1e-5f);
  }
  // A punch is not interrupted: the queued action starts when it ends.
  Actor actor = make_actor(o);
  EXPECT_OK(actor.play(jab));
  actor.step(0.1f);
  EXPECT_EQ(actor.perform(ActionId::StepBack).value(), PerformResult::Queued);
  bool finished = false;
  for (int guard = 0; guard < 1000 && actor.clip() == jab; ++guard) {
    actor.step(0.01f);
    for (const auto& e : actor.player().events()) finished |= e.type == ActorEventType::ActionFinished;
  }
  EXPECT_TRUE(finished);
  EXPECT_EQ(set.clips[actor.clip()].action, "step_back");
}

TEST(RuntimeActor, ImpactAndFinishEventsAreDeliveredOnce) {
  const AnimationSet& set = *clips().set;
  const int jab = set.find_clip("jab_01");
  const Clip& c = set.clips[jab];
  ASSERT_FALSE(c.events.empty());
  Actor actor = make_actor();
  EXPECT_OK(actor.play(jab));
  int impacts = 0, finished = 0;
  float impact_time = -1;
  for (int guard = 0; guard < 1000 && actor.clip() == jab; ++guard) {
    actor.step(0.01f);
    for (const auto& e : actor.player().events()) {
      if (e.type == ActorEventType::Impact) ++impacts, impact_time = e.time;
      if (e.type == ActorEventType::ActionFinished) ++finished;
    }
  }
  EXPECT_EQ(impacts, 1);
  EXPECT_EQ(finished, 1);
  // Clips carry foot contacts too: the impact is the one Impact event.
  const auto impact = std::find_if(c.events.begin(), c.events.end(), [](const ClipEvent& e) { return e.type == EventType::Impact; });
  ASSERT_NE(impact, c.events.end());
  EXPECT_NEAR(impact_time, impact->time, 1e-6);
}

TEST(RuntimeActor, BlendedTransitionsJumpLessThanACut) {
  const AnimationSet& set = *clips().set;
  std::vector<std::pair<int, int>> pairs;
  for (size_t a = 0; a < set.clips.size(); a += 3)
    for (size_t b = 1; b < set.clips.size(); b += 4) pairs.emplace_back(int(a), int(b));
  const auto cut = measure_transition_jumps(clips().set, pairs, TransitionMode::Cut, 0.2f);
  const auto fade = measure_transition_jumps(clips().set, pairs, TransitionMode::Crossfade, 0.2f);
  const auto inert = measure_transition_jumps(clips().set, pairs, TransitionMode::Inertialize, 0.2f);
  std::printf("velocity jump, m/s (max / median over %zu pairs): cut %.2f / %.2f, crossfade %.2f / %.2f, inertialization %.2f / %.2f\n",
              pairs.size(), cut.max, cut.median, fade.max, fade.median, inert.max, inert.median);
  EXPECT_LT(fade.median, cut.median);
  EXPECT_LT(inert.median, cut.median);
}

TEST(RuntimeAssets, BoutLoadsAndSkinningMatchesAReferenceLoop) {
  // The bout.glb that the CLI test cli.pack_draco packs once per test run (fixture bout_glb).
  auto bout = assets::load_bout(RINGSIDE_TEST_OUT "/cli/bout.glb");
  ASSERT_TRUE(bout) << bout.error().format();
  const auto& a = bout.value();
  const AnimationSet& set = *a.performers[0].animation;
  const assets::SkinnedMesh& mesh = *a.performers[0].mesh;
  EXPECT_EQ(set.clips.size(), 43u);  // Boxing_Toes' 36 and CMU subject 13's 7 uppercuts, retargeted
  EXPECT_EQ(mesh.lods.size(), 3u);
  EXPECT_EQ(mesh.skin_joints.size(), 21u);
  EXPECT_EQ(mesh.materials.size(), 5u);
  EXPECT_EQ(mesh.lods[0].triangle_count(), 16000u);
  EXPECT_NE(set.repertoire.find(ActionId::Jab), nullptr);

  // Two actors share the asset and keep their own state; the look starts from the materials.
  auto red = assets::make_actor(a.performers[0]).value(), blue = assets::make_actor(a.performers[0]).value();
  const auto look = assets::default_look(a.performers[0]);
  ASSERT_EQ(look.colours.size(), mesh.materials.size());
  EXPECT_EQ(look.colours[2], mesh.materials[2].base_color);
  EXPECT_OK(red.play(set.find_clip("jab_01")));
  red.step(0.19f);
  EXPECT_NE(red.clip(), blue.clip());

  // Sampling bout.glb itself (milliseconds API) against the ingested take's cut clips, every frame.
  {
    const auto& c = clips();
    std::vector<Transform> pose(set.skeleton.size());
    std::vector<Float4x4> world_m(pose.size());
    std::vector<pipeline::LocalTransform> local, world;
    double worst = 0;
    for (const auto& src : c.cut.animations) {
      const int ci = set.find_clip(src.name);
      ASSERT_GE(ci, 0) << src.name;
      for (int f = 0; f / c.take.frame_rate <= src.duration() + 1e-9; ++f) {
        ASSERT_TRUE(sample_ms(set.skeleton, set.clips[ci], f * 1000.0 / c.take.frame_rate, pose));
        ASSERT_TRUE((LocalToModelJob{&set.skeleton, pose, {}, world_m}).run());
        pipeline::sample_local_pose(c.cut, src, f / c.take.frame_rate, local);
        pipeline::local_to_world(c.cut, local, world);
        for (size_t j = 0; j < pose.size(); ++j)
          worst = std::max(worst, glm::distance(glm::dvec3(world_m[j].m[12], world_m[j].m[13], world_m[j].m[14]), world[j].translation));
      }
    }
    EXPECT_LT(worst, 0.00025 + 0.00002) << "bout.glb vs the ingested take: " << worst * 1000 << " mm";
  }

  const auto& lod = mesh.lods[0];
  const auto model = red.model();
  std::vector<Float4x4> palette(mesh.skin_joints.size());
  ASSERT_TRUE((skin::PaletteJob{model, mesh.skin_joints, mesh.inverse_bind, palette}).run());
  std::vector<float> out_p(lod.positions.size()), out_n(lod.normals.size());
  ASSERT_TRUE((skin::SkinningJob{palette, lod.positions, lod.normals, lod.joints, lod.weights, out_p, out_n}).run());
  double worst = 0;
  for (size_t v = 0; v < lod.vertex_count(); ++v) {
    glm::dvec3 acc(0.0);
    for (int k = 0; k < 4; ++k) {
      const double w = lod.weights[4 * v + k];
      if (w == 0) continue;
      const int j = lod.joints[4 * v + k];
      const glm::dmat4 M = glm::dmat4(glm::make_mat4(model[mesh.skin_joints[j]].m)) * glm::dmat4(glm::make_mat4(mesh.inverse_bind[j].m));
      acc += w * glm::dvec3(M * glm::dvec4(lod.positions[3 * v], lod.positions[3 * v + 1], lod.positions[3 * v + 2], 1.0));
    }
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(acc[c] - out_p[3 * v + c]));
  }
  EXPECT_LT(worst, 1e-5) << worst;
}

TEST(RuntimeFootLock, PlantedFeetStayPlantedAcrossTransitionsAndCorrections) {
  // The default bout (cleaned take: clips carry their foot contacts): the same actions with and
  // without foot locking, pushed around by corrections like the sim's keep-apart.
  auto bout = assets::load_bout(RINGSIDE_TEST_OUT "/cli/bout.glb");
  ASSERT_TRUE(bout) << bout.error().format();
  double cm[2] = {0, 0}, jitter[2] = {0, 0}, pops[2] = {0, 0};
  for (int locking = 0; locking < 2; ++locking) {
    ActorOptions o;
    o.foot_locking = locking == 1;
    auto a = assets::make_actor(bout.value().performers[0], o).value();
    ASSERT_EQ(a.foot_count(), 2);
    SlidingMeter meter;
    MotionMeter motion(a.model().size(), 0.01f);
    std::vector<Float3> joints(a.model().size());
    const ActionId actions[] = {ActionId::StepForward, ActionId::Jab, ActionId::StepBack, ActionId::Cross, ActionId::StepLeft, ActionId::TurnRightSmall, ActionId::Jab, ActionId::StepRight};
    for (int round = 0; round < 3; ++round)
      for (const ActionId action : actions) {
        EXPECT_OK(a.perform(action, QueueMode::Replace));
        for (int k = 0; k < 50; ++k) {
          a.step(0.01f);
          a.correct(0.002f * std::sin(k * 0.3f), 0.0015f);
          for (int f = 0; f < a.foot_count(); ++f) {
            const Float3 p = a.world(a.foot_node(f)).translation;
            meter.add(f, a.foot_planted(f), p.x, p.z, 0.01f);
          }
          const auto m = a.model();
          for (size_t j = 0; j < m.size(); ++j) joints[j] = {m[j].m[12], m[j].m[13], m[j].m[14]};
          if (k == 0) motion.mark_boundary();
          motion.add(joints);
        }
      }
    ASSERT_GT(meter.contacts(), 10);
    cm[locking] = meter.cm_per_contact();
    jitter[locking] = motion.jitter_rms();
    pops[locking] = motion.worst_pop();
  }
  std::printf("foot sliding per contact: %.2f cm unlocked, %.2f cm locked; jitter %.0f / %.0f m/s^3; worst pop %.0f / %.0f m/s^2\n",
              cm[0], cm[1], jitter[0], jitter[1], pops[0], pops[1]);
  EXPECT_LT(cm[1], 1.0);
  EXPECT_LT(cm[1], cm[0] / 10);
  // Locks blend in and out without pops: the motion is about as smooth as without them.
  EXPECT_LT(jitter[1], 1.5 * jitter[0]);
  EXPECT_LT(pops[1], 1.5 * pops[0]);
}
