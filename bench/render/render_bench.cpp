// bench_render — time per 3D image (1280×960 by default) and per 2D figure, medians of several
// runs, with LP_NUM_THREADS=1 (set before the first GL context unless already set). Also
// leaves the images of the demo scene in OUT_DIR for looking at them.
//
//   bench_render [OUT_DIR=/tmp/uavplan-render] [RUNS=5]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "bench/render/demo_scene.hpp"
#include "render/render.hpp"

using namespace uavplan;

static double median_ms(int runs, const std::function<void()>& f) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const auto a = std::chrono::steady_clock::now();
    f();
    const auto b = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double, std::milli>(b - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

int main(int argc, char** argv) {
  ::setenv("LP_NUM_THREADS", "1", 0);
  const std::filesystem::path out = argc > 1 ? argv[1] : "/tmp/uavplan-render";
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  std::filesystem::create_directories(out);
  const mission::Mission m = render::demo::mission();
  const plan::Plan p = render::demo::plan(m);
  const std::vector<double> deltas = render::demo::deltas(100000, 7);
  const std::vector<render::SweepPoint> sweep = render::demo::sweep();

  std::printf(
      "bench_render: demo scene 20x20 cells of 800 m, %zu waypoints, %d runs each, "
      "LP_NUM_THREADS=%s\n",
      p.trajectory.size(), runs, std::getenv("LP_NUM_THREADS"));
  std::printf("%-34s %10s\n", "image", "median ms");
  auto row = [&](const char* name, const std::function<void()>& f) {
    std::printf("%-34s %10.1f\n", name, median_ms(runs, f));
    std::fflush(stdout);
  };
  for (int ss : {1, 2}) {
    render::RenderOptions o;
    o.supersample = ss;
    o.view = render::View::overview;
    std::string name = "3d overview 1280x960 ss=" + std::to_string(ss);
    row(name.c_str(), [&] {
      render::render_mission_3d(m, &p, o, out / ("3d_overview_ss" + std::to_string(ss) + ".png"));
    });
    o.view = render::View::top;
    name = "3d top 1280x960 ss=" + std::to_string(ss);
    row(name.c_str(), [&] {
      render::render_mission_3d(m, &p, o, out / ("3d_top_ss" + std::to_string(ss) + ".png"));
    });
  }
  const render::FigureOptions f;
  render::FigureOptions sq = f;
  sq.height_px = 800;
  row("policy map 1000x800",
      [&] { render::render_policy_map(m, p.policy, p.route, sq, out / "policy.png"); });
  row("convergence 1000x750, 100k eps",
      [&] { render::render_convergence(deltas, 35000, f, out / "convergence.png"); });
  render::FigureOptions fs = f;
  fs.title = "Success probability vs extra power stations (synthetic demo data)";
  row("sweep 1000x750", [&] { render::render_sweep(sweep, fs, out / "sweep.png"); });
  row("battery 1000x750", [&] { render::render_battery(m, p, f, out / "battery.png"); });
  row("coverage map 1000x750",
      [&] { render::render_coverage_map(m, 80.0, f, out / "coverage.png"); });
  render::RenderAllOptions all;
  all.deltas = deltas;
  all.convergence_episode = 35000;
  row("render_all (6 images, ss=2)", [&] { render::render_all(m, p, out / "all", all); });
  std::printf("images in %s\n", out.c_str());
  return 0;
}
