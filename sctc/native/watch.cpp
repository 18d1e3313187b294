// What an episode watches at the perception rate, compiled: the bounding test of the
// arm's collision geoms against the seated user's keep-out volumes, the arm's joints
// against their stops, the TCP's distance to the head (sctc/native/watch.py binds it).
// Plain C++ on MuJoCo's arrays (the pointers of the episode's MjData): nothing to link.
#include <cmath>
#include <vector>

namespace {

struct Watch {
  // MuJoCo's arrays
  const double* qpos;
  const double* geom_xpos;  // ngeom x 3
  const double* geom_xmat;  // ngeom x 9 (row-major)
  const double* site_xpos;  // nsite x 3
  // the keep-out volumes and the robot's geoms
  std::vector<int> geoms, vols;
  std::vector<double> rb, half, radius;
  int tcp_site, head;  // the head volume's index in vols
  double head_radius;
  // the joints' bands: at a stop (lo_m, hi_m), near one (lo_r, hi_r)
  std::vector<int> adr;
  std::vector<double> lo_m, hi_m, lo_r, hi_r;
};

}  // namespace

extern "C" {

void* sctc_watch_new(const double* qpos, const double* geom_xpos, const double* geom_xmat,
                     const double* site_xpos, int G, const int* geoms, const double* rb,
                     int V, const int* vols, const double* half, const double* radius,
                     int tcp_site, int head, double head_radius, int J, const int* adr,
                     const double* lo_m, const double* hi_m, const double* lo_r,
                     const double* hi_r) {
  auto* w = new Watch();
  w->qpos = qpos;
  w->geom_xpos = geom_xpos;
  w->geom_xmat = geom_xmat;
  w->site_xpos = site_xpos;
  w->geoms.assign(geoms, geoms + G);
  w->rb.assign(rb, rb + G);
  w->vols.assign(vols, vols + V);
  w->half.assign(half, half + V);
  w->radius.assign(radius, radius + V);
  w->tcp_site = tcp_site;
  w->head = head;
  w->head_radius = head_radius;
  w->adr.assign(adr, adr + J);
  w->lo_m.assign(lo_m, lo_m + J);
  w->hi_m.assign(hi_m, hi_m + J);
  w->lo_r.assign(lo_r, lo_r + J);
  w->hi_r.assign(hi_r, hi_r + J);
  return w;
}

void sctc_watch_free(void* h) { delete static_cast<Watch*>(h); }

// The pairs (volume i, geom j) whose bounding test fails, written to ``pairs`` (2 ints
// each, volume-major as numpy's nonzero gives them); returns their number. ``codes``: per
// joint, 1 at its lower stop, 2 at its upper one, 4 near either (JointLimitWatch.codes).
// ``out[0]``: the TCP's distance to the head volume's surface [m] (V > 0).
int sctc_watch_run(void* h, int* pairs, int* codes, double* out) {
  const Watch& w = *static_cast<Watch*>(h);
  int n = 0;
  const int G = static_cast<int>(w.geoms.size()), V = static_cast<int>(w.vols.size());
  for (int i = 0; i < V; ++i) {
    const double* c = w.geom_xpos + 3 * w.vols[i];
    const double* m = w.geom_xmat + 9 * w.vols[i];
    const double ax = m[2], ay = m[5], az = m[8];  // the volume's z axis
    for (int j = 0; j < G; ++j) {
      const double* p = w.geom_xpos + 3 * w.geoms[j];
      const double rx = p[0] - c[0], ry = p[1] - c[1], rz = p[2] - c[2];
      double along = rx * ax + ry * ay + rz * az;
      along = std::fmin(std::fmax(along, -w.half[i]), w.half[i]);
      const double px = rx - along * ax, py = ry - along * ay, pz = rz - along * az;
      const double gap = std::sqrt(px * px + py * py + pz * pz) - w.radius[i];
      if (gap < w.rb[j]) {
        pairs[2 * n] = i;
        pairs[2 * n + 1] = j;
        ++n;
      }
    }
  }
  for (size_t k = 0; k < w.adr.size(); ++k) {
    const double q = w.qpos[w.adr[k]];
    codes[k] = (q <= w.lo_m[k] ? 1 : 0) + (q >= w.hi_m[k] ? 2 : 0) +
               ((q <= w.lo_r[k] || q >= w.hi_r[k]) ? 4 : 0);
  }
  if (V > 0 && w.tcp_site >= 0) {
    const double* p = w.site_xpos + 3 * w.tcp_site;
    const double* c = w.geom_xpos + 3 * w.vols[w.head];
    const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
    out[0] = std::sqrt(dx * dx + dy * dy + dz * dz) - w.head_radius;
  }
  return n;
}

// The liquid's spheres (points ``geom_xpos[geoms]``) inside a container: a cylinder of
// radius ``r`` about the body's z axis, from 5 mm below its origin to 2 cm over its rim
// ``h``. ``out[0]``: the points in the source; ``out[1]``: in the target and not the source
// (sctc.episode.liquid.LiquidGauge).
void sctc_liquid_count(const double* geom_xpos, const double* xmat, const double* xpos,
                       const int* geoms, int n, int src, double src_r, double src_h, int dst,
                       double dst_r, double dst_h, int* out) {
  auto inside = [&](const double* x, int b, double r, double h) {
    const double* R = xmat + 9 * b;
    const double* p = xpos + 3 * b;
    const double dx = x[0] - p[0], dy = x[1] - p[1], dz = x[2] - p[2];
    const double lx = dx * R[0] + dy * R[3] + dz * R[6];
    const double ly = dx * R[1] + dy * R[4] + dz * R[7];
    const double lz = dx * R[2] + dy * R[5] + dz * R[8];
    return std::hypot(lx, ly) < r && lz > -0.005 && lz < h + 0.02;
  };
  int in_src = 0, in_dst = 0;
  for (int i = 0; i < n; ++i) {
    const double* x = geom_xpos + 3 * geoms[i];
    if (inside(x, src, src_r, src_h)) {
      ++in_src;
    } else if (inside(x, dst, dst_r, dst_h)) {
      ++in_dst;
    }
  }
  out[0] = in_src;
  out[1] = in_dst;
}

}  // extern "C"
