// `herdbench animate RUN_DIR --out FILE [--fps N] [--speed X]`: a GIF or MP4
// of a run folder of `herdbench simulate`, frames taken at fixed steps of
// simulated time, drawn by bench/report/animate_run.py (docs/plotting.md).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "apps/cli_commands.h"
#include "apps/run_drawing.h"
#include "bench/process/child_process.h"
#include <herdbench/sim/output/output_error.h>

namespace herdbench::cli {
namespace {

// A GIF's frame delays are hundredths of a second.
constexpr int kMaxGifFps = 50;
constexpr int kMaxFps = 240;

struct AnimateArgs {
  std::string run_dir;
  std::string out;
  int fps = 20;
  double speed = 1.0;
};

/// $HERDBENCH_FFMPEG, or ffmpeg on PATH; "" when neither is an executable.
std::string FindFfmpeg() {
  if (const char* env = std::getenv("HERDBENCH_FFMPEG"); env && *env) {
    return ::access(env, X_OK) == 0 ? env : "";
  }
  return process::FindOnPath("ffmpeg");
}

}  // namespace

Command AddAnimateCommand(CLI::App& app) {
  auto args = std::make_shared<AnimateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "animate",
      "Animate a run folder of `herdbench simulate` as a GIF or an MP4 "
      "(ffmpeg)");
  cmd->add_option("RUN_DIR", args->run_dir,
                  "run folder with summary.json and trajectory.csv")
      ->required();
  cmd->add_option("--out", args->out,
                  "film to write; its extension (.gif, .mp4) is the format")
      ->required();
  cmd->add_option("--fps", args->fps,
                  "frames per second (default 20; at most 50 for a GIF)");
  cmd->add_option("--speed", args->speed,
                  "simulated seconds per second of film (default 1)");
  return [args]() {
    RunDrawing drawing;
    drawing.command = "animate";
    drawing.format = OutputFormat(args->out, {"gif", "mp4"});
    const int max_fps = drawing.format == "gif" ? kMaxGifFps : kMaxFps;
    if (args->fps < 1 || args->fps > max_fps) {
      throw OutputError(
          "--fps: expected a whole number of frames per second "
          "in [1, " +
          std::to_string(max_fps) + "] for ." + drawing.format + ", got " +
          std::to_string(args->fps));
    }
    if (!std::isfinite(args->speed) || args->speed <= 0) {
      char given[40];
      std::snprintf(given, sizeof given, "%g", args->speed);
      throw OutputError(
          "--speed: expected simulated seconds per second > 0, got " +
          std::string(given));
    }
    CheckRunFolder(args->run_dir);
    drawing.run_dir = args->run_dir;
    drawing.out = args->out;
    drawing.script = "animate_run.py";
    char speed[40];
    std::snprintf(speed, sizeof speed, "%.17g", args->speed);
    drawing.script_args = {"--fps", std::to_string(args->fps), "--speed",
                           speed};
    if (drawing.format == "mp4") {
      const std::string ffmpeg = FindFfmpeg();
      if (ffmpeg.empty()) {
        std::fprintf(stderr,
                     "herdbench animate: error: an MP4 needs ffmpeg, and "
                     "none was found (%s); install it (Debian: apt-get "
                     "install ffmpeg), or write a .gif\n",
                     std::getenv("HERDBENCH_FFMPEG") != nullptr
                         ? "HERDBENCH_FFMPEG is not an executable"
                         : "not on PATH");
        return 3;
      }
      drawing.script_args.insert(drawing.script_args.end(),
                                 {"--ffmpeg", ffmpeg});
    }
    const int rc = DrawRun(drawing);
    if (rc == 0) std::printf("animate: %s\n", args->out.c_str());
    return rc;
  };
}

}  // namespace herdbench::cli
