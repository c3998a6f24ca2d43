#include "app/cli/bench_skin.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "app/cli/bench_stats.hpp"
#include "app/cli/json_writer.hpp"
#include "app/cli/packed/packed_skinning.hpp"
#include "core/error.hpp"
#include "core/io/model_loader.hpp"
#include "core/model/skin_weights.hpp"
#include "core/skin/fast_skinning.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "core/skin/skinning_spans.hpp"
#include "core/skin/thread_pool.hpp"

namespace skinlab::cli {

namespace {

using Clock = std::chrono::steady_clock;

// A model's skinning inputs repeated until there are at least `min_vertices`,
// each copy moved one model size further along a grid.
struct Workload {
  std::string model;
  std::size_t model_vertices = 0;
  std::size_t copies = 0;
  std::vector<glm::vec3> rest_positions, rest_normals;
  SkinWeights weights;
  std::vector<glm::mat4> matrices;  // random rigid frames, fixed seed
  std::size_t vertex_count() const { return rest_positions.size(); }
};

Workload make_workload(const Model& model, std::size_t min_vertices) {
  Workload w;
  w.model = model.name;
  const Mesh& mesh = model.mesh;
  w.model_vertices = mesh.vertex_count();
  if (w.model_vertices == 0 || model.joint_count() == 0) throw Error(model.name + " has no vertices or no joints");
  const std::vector<glm::vec3> normals =
      mesh.normals.size() == w.model_vertices ? mesh.normals : compute_vertex_normals(mesh.positions, mesh.indices);
  w.copies = (min_vertices + w.model_vertices - 1) / w.model_vertices;
  const Bounds b = compute_bounds(mesh.positions);
  const glm::vec3 size = b.max - b.min;
  const std::size_t n = w.copies * w.model_vertices;
  w.rest_positions.reserve(n);
  w.rest_normals.reserve(n);
  w.weights.joints.reserve(n * kMaxInfluences);
  w.weights.weights.reserve(n * kMaxInfluences);
  for (std::size_t c = 0; c < w.copies; ++c) {
    const glm::vec3 offset(static_cast<float>(c % 16) * size.x, 0.0f, static_cast<float>(c / 16) * size.z);
    for (const glm::vec3& p : mesh.positions) w.rest_positions.push_back(p + offset);
    w.rest_normals.insert(w.rest_normals.end(), normals.begin(), normals.end());
    w.weights.joints.insert(w.weights.joints.end(), model.weights.joints.begin(), model.weights.joints.end());
    w.weights.weights.insert(w.weights.weights.end(), model.weights.weights.begin(), model.weights.weights.end());
  }
  std::mt19937 rng(20261212u);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const float reach = 0.25f * b.diagonal();
  for (int j = 0; j < model.joint_count(); ++j) {
    const glm::quat q = glm::normalize(glm::quat(1.0f + unit(rng), unit(rng), unit(rng), unit(rng)));
    glm::mat4 m = glm::mat4_cast(q);
    m[3] = glm::vec4(reach * unit(rng), reach * unit(rng), reach * unit(rng), 1.0f);
    w.matrices.push_back(m);
  }
  return w;
}

// The plain scalar loop the optimized path is measured against: per vertex, the
// project's one per-vertex blend (blend_skinning_matrix, as the reference job, the
// inspector and `inspect` use it), applied to the position and to the normal, the
// normal renormalized.
void skin_scalar(const Workload& w, std::span<glm::vec3> out_p, std::span<glm::vec3> out_n) {
  for (std::size_t v = 0; v < w.vertex_count(); ++v) {
    const glm::mat4 b = blend_skinning_matrix(&w.weights.joints[v * kMaxInfluences],
                                              &w.weights.weights[v * kMaxInfluences], w.matrices);
    out_p[v] = glm::vec3(b * glm::vec4(w.rest_positions[v], 1.0f));
    const glm::vec3 bn = glm::mat3(b) * w.rest_normals[v];
    const float length = glm::length(bn);
    out_n[v] = length > 0.0f ? bn / length : w.rest_normals[v];
  }
}

struct Outputs {
  std::vector<glm::vec3> positions, normals;
  explicit Outputs(std::size_t n) : positions(n), normals(n) {}
};

FastSkinningJob fast_job(const Workload& w, Outputs& out, ThreadPool& pool, int threads, bool portable) {
  FastSkinningJob job;
  set_spans(job, w.rest_positions, w.rest_normals, w.weights, out.positions, out.normals);
  job.skinning_matrices = w.matrices;
  job.pool = &pool;
  job.max_threads = threads;
  job.portable_only = portable;
  return job;
}

// Largest difference from the scalar loop: positions relative to (1 + |p|), normals absolute.
struct Difference {
  double position = 0.0, normal = 0.0;
  std::size_t vertex = 0;
};

Difference compare(const Outputs& got, const Outputs& want) {
  Difference d;
  for (std::size_t v = 0; v < want.positions.size(); ++v) {
    const double p = glm::length(got.positions[v] - want.positions[v]) / (1.0 + glm::length(want.positions[v]));
    const double n = glm::length(got.normals[v] - want.normals[v]);
    if (!(p <= d.position) || !(n <= d.normal)) d.vertex = v;  // NaN counts as worst
    if (!(p <= d.position)) d.position = std::isnan(p) ? INFINITY : p;
    if (!(n <= d.normal)) d.normal = std::isnan(n) ? INFINITY : n;
  }
  return d;
}

// Bytes the skinning loop moves per vertex: it reads the rest position and normal,
// six joints and six weights, and writes the position and normal.
constexpr std::size_t kBytesRead = 2 * sizeof(glm::vec3) + kMaxInfluences * (sizeof(std::int32_t) + sizeof(float));
constexpr std::size_t kBytesWritten = 2 * sizeof(glm::vec3);

// A memcpy moving as many bytes as a skinning loop (it reads and writes half of
// them each), shared out in chunks over the pool as the skinning is
// (simd_dispatch.hpp), 1 MiB each.
struct MemoryCopy {
  std::size_t bytes;
  std::vector<unsigned char> from, to;

  // `bytes_moved`: what the loop reads and writes in all.
  explicit MemoryCopy(std::size_t bytes_moved) : bytes(bytes_moved / 2), from(bytes), to(bytes, 0) {
    // Bytes that do not repeat: pages of one value could be merged or compressed by
    // the system, and read faster than memory allows.
    std::uint64_t state = 0x9e3779b97f4a7c15u;
    for (unsigned char& byte : from) {
      state ^= state << 13, state ^= state >> 7, state ^= state << 17;  // xorshift64
      byte = static_cast<unsigned char>(state >> 56);
    }
  }
  void run(ThreadPool& pool, int parts) {
    constexpr std::size_t kChunk = std::size_t{1} << 20;
    std::atomic<std::size_t> next{0};
    pool.run(parts, [&](int) {
      for (std::size_t begin; (begin = next.fetch_add(kChunk)) < bytes;)
        std::memcpy(to.data() + begin, from.data() + begin, std::min(kChunk, bytes - begin));
    });
  }
};

// The packed job's largest differences from the scalar loop (check_packed).
struct PackedDifference {
  double model = 0.0, tiled = 0.0, normal = 0.0;
};

enum SkinKind {
  kScalar,
  kFast1,
  kFastMt,
  kPortable1,
  kCopy1,
  kCopyMt,
  kPacked1,
  kPackedMt,
  kPackedCopy1,
  kPackedCopyMt,
  kKinds
};
constexpr int kRounds = 15;

// What bench skin measures and prints.
struct SkinFigures {
  std::size_t vertices = 0, copy_bytes = 0;
  int cores = 1;
  double mvps[kKinds] = {}, ms[kKinds] = {};
  double bound = 0.0;                            // the faster memcpy, in Mvertices/s
  double packed_bound = 0.0;                     // the same for the bytes the packed job moves
  std::string packed_skipped;                    // why the packed job did not run, or empty
  double packed_read = 0.0, packed_slots = 0.0;  // bytes read a vertex, influences blended a vertex
  double packed_palettes = 0.0;                  // the share of its vertices in palette groups
  PackedDifference packed_worst;                 // of the packed outputs from the scalar loop's
  double model_size = 0.0;                       // the model's bounding-box diagonal
  double split_s = 0.0;                          // the pool's wake-up and wait for an empty task
  Difference worst;                              // of the optimized outputs from the scalar loop's
};

// The pool's own cost: waking the workers for an empty task and waiting for them.
double split_seconds(ThreadPool& pool, int cores) {
  std::vector<double> split;
  for (int i = 0; i < 2000; ++i) {
    const Clock::time_point start = Clock::now();
    pool.run(cores, [](int) {});
    split.push_back(seconds_since(start));
  }
  return median(split);
}

// No figure before the optimized outputs are shown to match the scalar loop's.
Difference check_against_scalar(std::span<const Outputs* const> outputs, const Outputs& scalar) {
  Difference worst;
  for (const Outputs* out : outputs) {
    const Difference d = compare(*out, scalar);
    if (!(d.position < 1e-5) || !(d.normal < 1e-5))
      throw Error("bench skin: the optimized path differs from the scalar loop at vertex " + std::to_string(d.vertex) +
                  " (position " + std::to_string(d.position) + ", normal " + std::to_string(d.normal) + ")");
    worst.position = std::max(worst.position, d.position);
    worst.normal = std::max(worst.normal, d.normal);
  }
  return worst;
}

// The packed job's outputs against the scalar loop's: positions within 1e-4 of the
// model's size (the accuracy asked of a packed layout when one was proposed) on the
// model itself (the first copy, where the
// workload's joints are); over the tiled copies, up to 16 model sizes away, within 1e-4
// of the size plus the rest position's distance from the origin (the 16-bit weights'
// error grows with it: packed_skin.hpp; the skinned position can come back near the
// origin, so its own length is not the scale). Normals within 1e-3.
PackedDifference check_packed(const Workload& w, const Outputs& packed, const Outputs& scalar, double model_size) {
  PackedDifference d;
  std::size_t worst[3] = {};  // the vertex of each largest difference: model, tiled, normal
  const auto keep = [](double value, double& largest, std::size_t& at, std::size_t v) {
    if (value <= largest) return;
    largest = std::isnan(value) ? INFINITY : value;  // NaN counts as worst
    at = v;
  };
  for (std::size_t v = 0; v < scalar.positions.size(); ++v) {
    const double error = glm::length(packed.positions[v] - scalar.positions[v]);
    keep(v < w.model_vertices ? error / model_size : 0.0, d.model, worst[0], v);
    keep(error / (model_size + glm::length(w.rest_positions[v])), d.tiled, worst[1], v);
    keep(glm::length(packed.normals[v] - scalar.normals[v]), d.normal, worst[2], v);
  }
  const bool model_ok = d.model <= 1e-4, tiled_ok = d.tiled <= 1e-4;
  if (!model_ok || !tiled_ok || !(d.normal <= 1e-3))
    throw Error("bench skin: the packed job differs from the scalar loop at vertex " +
                std::to_string(!model_ok   ? worst[0]
                               : !tiled_ok ? worst[1]
                                           : worst[2]) +
                " (position " + std::to_string(d.model) + " of the size on the model, " + std::to_string(d.tiled) +
                " over the copies; normal " + std::to_string(d.normal) + ")");
  return d;
}

// The packed form of the workload, built once (as a model's would be, offline); a
// model that cannot be packed (over 256 joints) leaves the error and no vertices.
PackedSkinResult packed_workload(const Workload& w) {
  return build_packed_skin(w.rest_positions, w.rest_normals, w.weights.joints, w.weights.weights);
}

// Influences blended a vertex by the packed job (a slot group's slots, a palette's
// joints), its groups' padding included.
double packed_slots(const PackedSkin& skin) {
  double slots = 0.0;
  for (std::size_t g = 0; g < skin.group_count(); ++g)
    slots += static_cast<double>(skin.shapes[g].count) *
             static_cast<double>(std::min(PackedSkin::kGroup, skin.vertex_count - g * PackedSkin::kGroup));
  return slots / static_cast<double>(skin.vertex_count);
}

// The share of the vertices in palette groups.
double packed_palettes(const PackedSkin& skin) {
  double vertices = 0.0;
  for (std::size_t g = 0; g < skin.group_count(); ++g)
    if (skin.shapes[g].palette)
      vertices += static_cast<double>(std::min(PackedSkin::kGroup, skin.vertex_count - g * PackedSkin::kGroup));
  return vertices / static_cast<double>(skin.vertex_count);
}

// Interleaved rounds of every kind, so that a noisy moment costs every figure
// alike; the first is a warm-up. Then the checks and the medians.
SkinFigures measure_skinning(const Workload& w, ThreadPool& pool, int cores) {
  const std::size_t n = w.vertex_count();
  Outputs scalar_out(n), fast1_out(n), fastmt_out(n), portable_out(n), packed1_out(n), packedmt_out(n);
  const FastSkinningJob fast1 = fast_job(w, fast1_out, pool, 1, false);
  const FastSkinningJob fastmt = fast_job(w, fastmt_out, pool, cores, false);
  const FastSkinningJob portable1 = fast_job(w, portable_out, pool, 1, true);
  if (!fast1.validate()) throw Error("bench skin: " + w.model + ": joint indices out of range");
  const PackedSkinResult packed = packed_workload(w);
  const PackedSkin& skin = packed.skin;
  const bool with_packed = packed.error.empty();
  const PackedSkinningJob packed1{SimdJob{&pool, 1}, &skin, w.matrices, packed1_out.positions, packed1_out.normals};
  const PackedSkinningJob packedmt{SimdJob{&pool, cores}, &skin, w.matrices, packedmt_out.positions,
                                   packedmt_out.normals};
  if (with_packed && !packed1.validate()) throw Error("bench skin: " + w.model + ": the packed job does not validate");
  MemoryCopy copy(n * (kBytesRead + kBytesWritten));
  MemoryCopy packed_copy(with_packed ? skin.bytes() + n * kBytesWritten : 0);
  std::vector<double> times[kKinds];
  for (int round = 0; round <= kRounds; ++round) {
    for (int kind = 0; kind < (with_packed ? kKinds : kPacked1); ++kind) {
      const Clock::time_point start = Clock::now();
      switch (kind) {
        case kScalar: skin_scalar(w, scalar_out.positions, scalar_out.normals); break;
        case kFast1: fast1.run(); break;
        case kFastMt: fastmt.run(); break;
        case kPortable1: portable1.run(); break;
        case kCopy1: copy.run(pool, 1); break;
        case kCopyMt: copy.run(pool, cores); break;
        case kPacked1: packed1.run(); break;
        case kPackedMt: packedmt.run(); break;
        case kPackedCopy1: packed_copy.run(pool, 1); break;
        case kPackedCopyMt: packed_copy.run(pool, cores); break;
      }
      if (round > 0) times[kind].push_back(seconds_since(start));
    }
  }
  SkinFigures f;
  f.vertices = n;
  f.copy_bytes = copy.bytes;
  f.packed_skipped = packed.error;
  f.cores = cores;
  f.split_s = split_seconds(pool, cores);
  const Outputs* checked[] = {&fast1_out, &fastmt_out, &portable_out};
  f.worst = check_against_scalar(checked, scalar_out);
  const std::vector<glm::vec3> one_model(w.rest_positions.begin(),
                                         w.rest_positions.begin() + static_cast<std::ptrdiff_t>(w.model_vertices));
  f.model_size = compute_bounds(one_model).diagonal();
  if (with_packed) {
    f.packed_read = static_cast<double>(skin.bytes()) / static_cast<double>(n);
    f.packed_slots = packed_slots(skin);
    f.packed_palettes = packed_palettes(skin);
    const PackedDifference p1 = check_packed(w, packed1_out, scalar_out, f.model_size);
    const PackedDifference pmt = check_packed(w, packedmt_out, scalar_out, f.model_size);
    f.packed_worst = {std::max(p1.model, pmt.model), std::max(p1.tiled, pmt.tiled), std::max(p1.normal, pmt.normal)};
  }
  for (int kind = 0; kind < kKinds; ++kind) {
    if (times[kind].empty()) continue;  // the packed kinds of a model that cannot be packed
    const double t = median(times[kind]);
    f.ms[kind] = 1e3 * t;
    f.mvps[kind] = static_cast<double>(n) / t / 1e6;
  }
  f.bound = std::max(f.mvps[kCopy1], f.mvps[kCopyMt]);
  f.packed_bound = std::max(f.mvps[kPackedCopy1], f.mvps[kPackedCopyMt]);
  return f;
}

void print_skin_json(const SkinFigures& f) {
  JsonWriter j;
  j.begin_object();
  j.field("vertices", f.vertices).field("influences", kMaxInfluences).field("threads", f.cores);
  j.field("scalar_mvps", f.mvps[kScalar]).field("optimized_1t_mvps", f.mvps[kFast1]);
  j.field("optimized_mt_mvps", f.mvps[kFastMt]).field("memory_bound_mvps", f.bound);
  if (f.packed_skipped.empty()) {
    j.field("packed_1t_mvps", f.mvps[kPacked1]).field("packed_mt_mvps", f.mvps[kPackedMt]);
    j.field("packed_memory_bound_mvps", f.packed_bound).field("packed_bytes_per_vertex", f.packed_read + kBytesWritten);
  }
  j.end_object();
  std::printf("%s\n", j.str().c_str());
}

// The packed job's rows (after the optimized ones) and its memory bound's.
void print_packed_rows(const SkinFigures& f) {
  if (!f.packed_skipped.empty()) {
    std::printf("%-34s %12s %9s   not run: %s\n", "packed", "-", "-", f.packed_skipped.c_str());
    return;
  }
  char label[64];
  std::printf("%-34s %12.1f %9.2f   %.2fx scalar\n", "packed, 1 thread", f.mvps[kPacked1], f.ms[kPacked1],
              f.mvps[kPacked1] / f.mvps[kScalar]);
  std::snprintf(label, sizeof label, "packed, %d threads", f.cores);
  std::printf("%-34s %12.1f %9.2f   %.2fx scalar, %.0f%% of its memory bound, %.0f%% of the float one\n", label,
              f.mvps[kPackedMt], f.ms[kPackedMt], f.mvps[kPackedMt] / f.mvps[kScalar],
              100.0 * f.mvps[kPackedMt] / f.packed_bound, 100.0 * f.mvps[kPackedMt] / f.bound);
  std::printf("%-34s %12.1f %9.2f   memcpy, 1 thread\n", "packed memory bound, 1 thread", f.mvps[kPackedCopy1],
              f.ms[kPackedCopy1]);
  std::snprintf(label, sizeof label, "packed memory bound, %d threads", f.cores);
  std::printf("%-34s %12.1f %9.2f   memcpy, %d threads\n", label, f.mvps[kPackedCopyMt], f.ms[kPackedCopyMt], f.cores);
}

// What the packed job moves and how close it came, and the targets of both jobs.
void print_packed_notes_and_targets(const SkinFigures& f) {
  const bool packed = f.packed_skipped.empty();
  if (packed) {
    std::printf(
        "packed memory bound: %.1f bytes a vertex (%.1f read: %.1f%% of the vertices in palette groups, with\n"
        "16-bit positions and normals, the others in slot groups, with floats; %.2f influences blended a vertex,\n"
        "the groups' padding included; %zu written) against a memcpy of %.1f bytes a vertex: %.1f Mvertices/s\n",
        f.packed_read + kBytesWritten, f.packed_read, 100.0 * f.packed_palettes, f.packed_slots, kBytesWritten,
        (f.packed_read + kBytesWritten) / 2, f.packed_bound);
    std::printf(
        "packed outputs (16-bit weights and rest data): largest position difference %.2g of the model's size "
        "(%.3g) on the model,\n%.2g of the size plus the rest position's distance from the origin over the tiled "
        "copies; normal %.2g\n",
        f.packed_worst.model, f.model_size, f.packed_worst.tiled, f.packed_worst.normal);
  }
  const auto met = [](bool yes) { return yes ? "met" : "NOT met"; };
  std::printf(
      "targets: 1 thread >= 4x scalar: optimized %s (%.2fx); all cores >= 85%% of the memory bound: "
      "optimized %s (%.0f%% of 96 bytes a vertex)\n",
      met(f.mvps[kFast1] >= 4.0 * f.mvps[kScalar]), f.mvps[kFast1] / f.mvps[kScalar],
      met(f.mvps[kFastMt] >= 0.85 * f.bound), 100.0 * f.mvps[kFastMt] / f.bound);
  if (!packed) return;
  std::printf("         packed: 1 thread %s (%.2fx); all cores %s (%.0f%% of its %.1f bytes a vertex)\n",
              met(f.mvps[kPacked1] >= 4.0 * f.mvps[kScalar]), f.mvps[kPacked1] / f.mvps[kScalar],
              met(f.mvps[kPackedMt] >= 0.85 * f.packed_bound), 100.0 * f.mvps[kPackedMt] / f.packed_bound,
              f.packed_read + kBytesWritten);
}

void print_skin_table(const Workload& w, const SkinFigures& f) {
  std::printf(
      "bench skin: %s (%zu vertices) tiled %zu times = %zu vertices, %d influences blended per vertex,\n"
      "positions and normals, %zu random rigid joint matrices (fixed seed)\n",
      w.model.c_str(), w.model_vertices, w.copies, f.vertices, kMaxInfluences, w.matrices.size());
  std::printf("machine: %d cores, %s; optimized kernel %s; median of %d runs after a warm-up\n\n", f.cores,
              cpu_model().c_str(), simd_kernels_name(), kRounds);
  std::printf("%-34s %12s %9s   %s\n", "", "Mvertices/s", "ms/run", "ratio");
  std::printf("%-34s %12.1f %9.2f   %.2fx scalar\n", "scalar loop", f.mvps[kScalar], f.ms[kScalar], 1.0);
  std::printf("%-34s %12.1f %9.2f   %.2fx scalar\n", "optimized, 1 thread", f.mvps[kFast1], f.ms[kFast1],
              f.mvps[kFast1] / f.mvps[kScalar]);
  char label[64];
  std::snprintf(label, sizeof label, "optimized, %d threads (all cores)", f.cores);
  std::printf("%-34s %12.1f %9.2f   %.2fx scalar, %.0f%% of the memory bound\n", label, f.mvps[kFastMt], f.ms[kFastMt],
              f.mvps[kFastMt] / f.mvps[kScalar], 100.0 * f.mvps[kFastMt] / f.bound);
  std::printf("%-34s %12.1f %9.2f   %.2fx scalar (the portable build, no AVX2)\n", "optimized portable, 1 thread",
              f.mvps[kPortable1], f.ms[kPortable1], f.mvps[kPortable1] / f.mvps[kScalar]);
  std::printf("%-34s %12.1f %9.2f   memcpy, 1 thread: %.2f GB/s\n", "memory bound, 1 thread", f.mvps[kCopy1],
              f.ms[kCopy1], 2.0 * static_cast<double>(f.copy_bytes) / (f.ms[kCopy1] * 1e6));
  std::snprintf(label, sizeof label, "memory bound, %d threads", f.cores);
  std::printf("%-34s %12.1f %9.2f   memcpy, %d threads: %.2f GB/s\n", label, f.mvps[kCopyMt], f.ms[kCopyMt], f.cores,
              2.0 * static_cast<double>(f.copy_bytes) / (f.ms[kCopyMt] * 1e6));
  print_packed_rows(f);
  std::printf(
      "\nmemory bound: %zu bytes a vertex (%zu read, %zu written) against a memcpy of %zu bytes a vertex\n"
      "(it reads and writes as many), the faster of 1 and %d threads: %.1f Mvertices/s\n",
      kBytesRead + kBytesWritten, kBytesRead, kBytesWritten, (kBytesRead + kBytesWritten) / 2, f.cores, f.bound);
  std::printf(
      "thread split: %.1f us a run (the pool's %d other thread(s) woken for an empty task, median of "
      "2000)\n",
      1e6 * f.split_s, f.cores - 1);
  std::printf(
      "outputs match the scalar loop: largest position difference %.2g (relative to 1 + |p|), "
      "normal %.2g\n",
      f.worst.position, f.worst.normal);
  print_packed_notes_and_targets(f);
}

}  // namespace

int bench_skin(const Options& o, const std::string& model) {
  ModelRequest request;
  request.model = model;
  const int min_vertices = o.integer("--vertices");
  if (min_vertices < 1) throw UsageError("--vertices expects a positive count");
  const Workload w = make_workload(load_model(request), static_cast<std::size_t>(min_vertices));
  const int cores = ThreadPool::hardware_threads();
  ThreadPool pool(cores);
  const SkinFigures f = measure_skinning(w, pool, cores);
  if (o.has("--json")) print_skin_json(f);
  else print_skin_table(w, f);
  return 0;
}

}  // namespace skinlab::cli
