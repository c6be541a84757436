#include "core/ops/simplify.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/util/errors.h"

namespace easytoy {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// Symmetric 4x4 quadric: A (3x3), b, c; error(p) = pᵀAp + 2 b·p + c.
struct Quadric {
    double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0, b0 = 0, b1 = 0, b2 = 0, c = 0;
    void add(const Quadric& o) {
        a00 += o.a00, a01 += o.a01, a02 += o.a02, a11 += o.a11, a12 += o.a12, a22 += o.a22;
        b0 += o.b0, b1 += o.b1, b2 += o.b2, c += o.c;
    }
    static Quadric plane(Vec3 n, double d, double w) {
        return {w * n.x * n.x, w * n.x * n.y, w * n.x * n.z, w * n.y * n.y, w * n.y * n.z, w * n.z * n.z,
                w * d * n.x,   w * d * n.y,   w * d * n.z,   w * d * d};
    }
    double error(Vec3 p) const {
        const double x = p.x, y = p.y, z = p.z;
        return x * (a00 * x + 2 * (a01 * y + a02 * z + b0)) + y * (a11 * y + 2 * (a12 * z + b1)) +
               z * (a22 * z + 2 * b2) + c;
    }
    // Minimiser of the error, if A is well conditioned.
    bool optimum(Vec3& p) const {
        const double c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
        const double det = a00 * c00 + a01 * c01 + a02 * c02;
        const double tr = a00 + a11 + a22;
        if (!(std::abs(det) > 1e-9 * tr * tr * tr)) return false;
        const double c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
        const double inv = -1.0 / det;
        p = {inv * (c00 * b0 + c01 * b1 + c02 * b2), inv * (c01 * b0 + c11 * b1 + c12 * b2),
             inv * (c02 * b0 + c12 * b1 + c22 * b2)};
        return true;
    }
};

// A candidate collapse. `stamp` is the sum of both ends' versions when it was queued: versions
// only grow, so an unchanged sum means neither end has changed since.
struct Entry {
    float cost;
    std::uint32_t a, b, stamp;
};

// The candidates ordered by cost, approximately: a bucket per 1/128 step of the cost's binary
// logarithm (the top 15 bits of the float), the lowest non-empty bucket found through a bitmap.
// Pushing and popping are O(1) at the ends of short vectors, where a binary heap of every edge
// spent half the simplification in cache misses; the order within 0.8% of cost does not matter
// for the result (measured: the same Hausdorff distance to four digits).
class CandidateQueue {
public:
    CandidateQueue() : buckets_(kBuckets), used_(kBuckets / 64, 0) {}
    bool empty() const { return size_ == 0; }
    void push(const Entry& e) {
        const std::uint32_t b = bucket(e.cost);
        buckets_[b].push_back(e);
        used_[b >> 6] |= std::uint64_t{1} << (b & 63);
        if (b < lowest_) lowest_ = b;
        ++size_;
    }
    Entry pop() {
        std::uint32_t w = lowest_ >> 6;
        std::uint64_t bits = used_[w] & (~std::uint64_t{0} << (lowest_ & 63));
        while (!bits) bits = used_[++w];
        const std::uint32_t b = (w << 6) | static_cast<std::uint32_t>(std::countr_zero(bits));
        lowest_ = b;
        std::vector<Entry>& v = buckets_[b];
        const Entry e = v.back();
        v.pop_back();
        if (v.empty()) used_[b >> 6] &= ~(std::uint64_t{1} << (b & 63));
        --size_;
        return e;
    }

private:
    static constexpr std::uint32_t kBuckets = 1u << 15;
    static std::uint32_t bucket(float cost) {
        // Non-negative finite floats order like their bit patterns.
        const float c = cost > 0 ? std::min(cost, std::numeric_limits<float>::max()) : 0.0f;
        return std::bit_cast<std::uint32_t>(c) >> 16;
    }
    std::vector<std::vector<Entry>> buckets_;
    std::vector<std::uint64_t> used_;
    std::uint32_t lowest_ = kBuckets - 1;
    std::size_t size_ = 0;
};

class Simplifier {
public:
    Simplifier(MeshArrays arrays, const Region& region, const SimplifyOptions& o)
        : m_(std::move(arrays)), options_(o), cos_max_(std::cos(o.max_normal_turn_deg * std::numbers::pi / 180)) {
        const std::size_t nv = m_.pos.size(), nf = m_.tri.size();
        const std::vector<char> in = face_mask(nf, region.faces);
        locked_.assign(nv, 0);
        if (!region.empty())
            for (std::size_t f = 0; f < nf; ++f)
                if (!in[f])
                    for (std::uint32_t v : m_.tri[f]) locked_[v] = 1;
        scope_faces_ = region.empty() ? nf : region.faces.size();
        dead_v_.assign(nv, 0);
        dead_f_.assign(nf, 0);
        stamp_.assign(nv, 0);
        mark_.assign(nv, 0);
        alive_faces_ = nf;
        auto [lo, hi] = bounds();
        const double diag = norm(hi - lo);
        min_double_area_ = 1e-14 * diag * diag;

        // Plane quadrics, weighted by area.
        q_.assign(nv, Quadric{});
        for (const auto& t : m_.tri) {
            const Vec3 n = cross(m_.pos[t[1]] - m_.pos[t[0]], m_.pos[t[2]] - m_.pos[t[0]]);
            const double len = norm(n);
            if (!(len > 0)) continue;
            const Vec3 u = (1.0 / len) * n;
            const Quadric fq = Quadric::plane(u, -dot(u, m_.pos[t[0]]), 0.5 * len);
            for (std::uint32_t v : t) q_[v].add(fq);
        }
        // Vertex → faces, in one array; a vertex's list is rewritten at the end when it grows.
        start_.assign(nv, 0);
        count_.assign(nv, 0);
        for (const auto& t : m_.tri)
            for (std::uint32_t v : t) ++count_[v];
        std::uint32_t s = 0;
        for (std::size_t v = 0; v < nv; ++v) {
            start_[v] = s;
            s += count_[v];
            count_[v] = 0;
        }
        refs_.reserve(static_cast<std::size_t>(s) * 3);
        refs_.resize(s);
        for (std::uint32_t f = 0; f < nf; ++f)
            for (std::uint32_t v : m_.tri[f]) refs_[start_[v] + count_[v]++] = f;
        // Every edge once (on a closed manifold each appears as a→b with a < b exactly once).
        for (const auto& t : m_.tri)
            for (int k = 0; k < 3; ++k)
                if (t[k] < t[(k + 1) % 3]) {
                    Vec3 p;
                    double cost;
                    if (place(t[k], t[(k + 1) % 3], p, cost))
                        heap_.push({static_cast<float>(cost), t[k], t[(k + 1) % 3], 0});
                }
    }

    std::size_t scope_faces() const { return scope_faces_; }
    std::size_t alive_faces() const { return alive_faces_; }

    //! Collapses until `target` faces remain or nothing can collapse. False when cancelled.
    void run(std::size_t target) {
        const std::size_t to_remove = alive_faces_ > target ? alive_faces_ - target : 0;
        std::size_t since_report = 0;
        while (alive_faces_ > target && !heap_.empty()) {
            const Entry e = heap_.pop();
            if (dead_v_[e.a] || dead_v_[e.b] || stamp_[e.a] + stamp_[e.b] != e.stamp) continue;
            if (!collapse(e.a, e.b)) continue;
            if (++since_report == 2048) {
                since_report = 0;
                const double done = 1.0 - static_cast<double>(alive_faces_ - target) / static_cast<double>(to_remove);
                if (options_.progress && !options_.progress(0.9 * done)) throw OperationCancelled();
            }
        }
    }

    MeshArrays result() const {
        MeshArrays out;
        std::vector<std::uint32_t> index(m_.pos.size(), kNone);
        std::vector<char> used(m_.pos.size(), 0);
        for (std::size_t f = 0; f < m_.tri.size(); ++f)
            if (!dead_f_[f])
                for (std::uint32_t v : m_.tri[f]) used[v] = 1;
        for (std::size_t v = 0; v < m_.pos.size(); ++v)
            if (used[v]) {
                index[v] = static_cast<std::uint32_t>(out.pos.size());
                out.pos.push_back(m_.pos[v]);
            }
        out.tri.reserve(alive_faces_);
        for (std::size_t f = 0; f < m_.tri.size(); ++f)
            if (!dead_f_[f]) {
                const auto& t = m_.tri[f];
                out.tri.push_back({index[t[0]], index[t[1]], index[t[2]]});
            }
        return out;
    }

private:
    std::pair<Vec3, Vec3> bounds() const {
        Vec3 lo = m_.pos.empty() ? Vec3{} : m_.pos[0], hi = lo;
        for (const Vec3& p : m_.pos) {
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
            hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
        }
        return {lo, hi};
    }

    // Where the collapse of edge ab puts the merged vertex, and at what cost.
    bool place(std::uint32_t a, std::uint32_t b, Vec3& p, double& cost) const {
        if (locked_[a] && locked_[b]) return false;
        Quadric q = q_[a];
        q.add(q_[b]);
        const Vec3 pa = m_.pos[a], pb = m_.pos[b];
        if (locked_[a]) {
            p = pa;
        } else if (locked_[b]) {
            p = pb;
        } else {
            const Vec3 mid = 0.5 * (pa + pb);
            const double len2 = dot(pb - pa, pb - pa);
            // A far optimum means a nearly flat quadric: fall back to the best of the ends and middle.
            if (!q.optimum(p) || dot(p - mid, p - mid) > 4 * len2) {
                const double ea = q.error(pa), eb = q.error(pb), em = q.error(mid);
                p = em <= ea && em <= eb ? mid : (ea <= eb ? pa : pb);
            }
        }
        cost = std::max(0.0, q.error(p));
        return true;
    }

    // The live faces of v, its list compacted in place.
    void live_faces(std::uint32_t v, std::vector<std::uint32_t>& out) {
        out.clear();
        std::uint32_t* list = refs_.data() + start_[v];
        std::uint32_t n = 0;
        for (std::uint32_t i = 0; i < count_[v]; ++i)
            if (!dead_f_[list[i]]) {
                list[n++] = list[i];
                out.push_back(list[i]);
            }
        count_[v] = n;
    }

    static bool has(const std::array<std::uint32_t, 3>& t, std::uint32_t v) { return t[0] == v || t[1] == v || t[2] == v; }

    // Would the faces of `fan` (minus those containing `other`) stay unflipped and non-degenerate
    // when `v` moves to p?
    bool fan_ok(const std::vector<std::uint32_t>& fan, std::uint32_t v, std::uint32_t other, Vec3 p) const {
        for (std::uint32_t f : fan) {
            const auto& t = m_.tri[f];
            if (has(t, other)) continue;
            const Vec3 a = m_.pos[t[0]], b = m_.pos[t[1]], c = m_.pos[t[2]];
            const Vec3 n_old = cross(b - a, c - a);
            const Vec3 na = t[0] == v ? p : a, nb = t[1] == v ? p : b, nc = t[2] == v ? p : c;
            const Vec3 n_new = cross(nb - na, nc - na);
            const double l_new = norm(n_new);
            if (!(l_new > min_double_area_)) return false;
            if (dot(n_new, n_old) < cos_max_ * l_new * norm(n_old)) return false;
        }
        return true;
    }

    bool collapse(std::uint32_t a, std::uint32_t b) {
        // Keep the locked end (it may not move); otherwise either end will do.
        const std::uint32_t k = locked_[b] ? b : a, r = k == a ? b : a;
        Vec3 p;
        double cost;
        if (!place(a, b, p, cost)) return false;
        live_faces(r, fan_r_);
        live_faces(k, fan_k_);
        // Link condition: r and k share exactly the two vertices opposite their edge.
        tick_ += 2;
        if (tick_ < 2) {  // wrapped: clear the marks
            std::fill(mark_.begin(), mark_.end(), 0);
            tick_ = 2;
        }
        int shared = 0;
        for (std::uint32_t f : fan_r_) {
            if (has(m_.tri[f], k)) ++shared;
            for (std::uint32_t w : m_.tri[f])
                if (w != r && w != k) mark_[w] = tick_;
        }
        if (shared != 2) return false;
        int common = 0;
        for (std::uint32_t f : fan_k_)
            for (std::uint32_t w : m_.tri[f])
                if (w != r && w != k && mark_[w] == tick_) {
                    mark_[w] = tick_ + 1;
                    ++common;
                }
        if (common != 2) return false;
        if (alive_faces_ <= 4) return false;
        if (!fan_ok(fan_r_, r, k, p) || !fan_ok(fan_k_, k, r, p)) return false;

        // Apply.
        m_.pos[k] = p;
        q_[k].add(q_[r]);
        dead_v_[r] = 1;
        for (std::uint32_t f : fan_r_)
            if (has(m_.tri[f], k)) {
                dead_f_[f] = 1;
                alive_faces_ -= 1;
            }
        const std::uint32_t new_start = static_cast<std::uint32_t>(refs_.size());
        for (std::uint32_t f : fan_k_)
            if (!dead_f_[f]) refs_.push_back(f);
        for (std::uint32_t f : fan_r_) {
            if (dead_f_[f]) continue;
            auto& t = m_.tri[f];
            for (auto& w : t)
                if (w == r) w = k;
            refs_.push_back(f);
        }
        start_[k] = new_start;
        count_[k] = static_cast<std::uint32_t>(refs_.size() - new_start);
        ++stamp_[k];
        // New costs for every edge at k.
        tick_ += 2;
        for (std::uint32_t i = 0; i < count_[k]; ++i)
            for (std::uint32_t w : m_.tri[refs_[start_[k] + i]])
                if (w != k && mark_[w] != tick_) {
                    mark_[w] = tick_;
                    Vec3 q;
                    double c;
                    if (place(k, w, q, c)) heap_.push({static_cast<float>(c), k, w, stamp_[k] + stamp_[w]});
                }
        return true;
    }

    MeshArrays m_;
    SimplifyOptions options_;
    double cos_max_;
    double min_double_area_ = 0;
    std::size_t scope_faces_ = 0, alive_faces_ = 0;
    std::vector<Quadric> q_;
    std::vector<char> locked_, dead_v_, dead_f_;
    std::vector<std::uint32_t> stamp_, mark_, start_, count_, refs_;
    std::uint32_t tick_ = 0;
    CandidateQueue heap_;
    std::vector<std::uint32_t> fan_r_, fan_k_;
};

}  // namespace

SimplifyResult simplify(Mesh& mesh, const Region& region, const SimplifyOptions& o) {
    if (!(o.max_normal_turn_deg > 0) || o.max_normal_turn_deg > 180)
        throw InvalidInput("max_normal_turn_deg must be in (0, 180]");
    MeshArrays arrays = to_arrays(mesh);
    opposite_halfedges(arrays);  // the precondition: closed and manifold (throws TopologyError naming the edge)
    const std::size_t total = arrays.tri.size();
    Simplifier s(std::move(arrays), region, o);
    std::size_t target = 0;
    if (o.target_faces > 0) {
        if (o.target_faces < 4) throw InvalidInput("target_faces must be at least 4");
        if (o.target_faces > total)
            throw InvalidInput("target_faces " + std::to_string(o.target_faces) + " is more than the " +
                               std::to_string(total) + " faces the object has");
        target = o.target_faces;
    } else {
        if (!(o.ratio > 0) || o.ratio > 1) throw InvalidInput("ratio must be in (0, 1]");
        const auto removed = static_cast<std::size_t>(std::llround((1 - o.ratio) * static_cast<double>(s.scope_faces())));
        target = std::max<std::size_t>(4, total - removed);
    }
    SimplifyResult r;
    s.run(target);
    r.faces = s.alive_faces();
    r.reached_target = r.faces <= target;
    if (r.faces == total) return r;
    Mesh result = to_mesh(s.result());
    if (o.progress && !o.progress(1.0)) throw OperationCancelled();
    mesh = std::move(result);
    return r;
}

}  // namespace easytoy
