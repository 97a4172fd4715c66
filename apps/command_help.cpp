// Help texts and typo suggestions of the command line (apps/command_help.hpp).
#include "apps/command_help.hpp"

#include <algorithm>
#include <cctype>

namespace icetank::cli {

namespace {

const std::vector<CommandHelp> kHelps = {
    {"run", "run a scenario file or a built-in scenario",
     "usage: icetank run SCENARIO.xml|NAME [--threads N] [--out DIR] [--steps N] [--quiet]\n"
     "                   [--set PATH=VALUE ...] [--checkpoint-every S] [--checkpoint-every-sim S]\n"
     "       icetank run --restart CHECKPOINT [--threads N] [--steps N] [--quiet]\n"
     "  runs a scenario file or a built-in one (default, dp_fullscale, moored_cone, level_icebreaker, field_100k)\n"
     "  --threads N  worker threads, 0..4096 (0: all hardware threads; default: the scenario's <threads>)\n"
     "  --out DIR    output folder (default: the scenario's <output><directory>)\n"
     "  --steps N    steps to run, 1..1000000000 (default: the scenario's <steps> or <duration_s>)\n"
     "  --quiet      no progress output\n"
     "  --set PATH=VALUE  override an element (or PATH@attribute) before reading, as in `check`, e.g.\n"
     "                    --set output/vessel_contacts_every_step=true\n"
     "  --checkpoint-every S      a checkpoint every S s of wall time (0: never; default: the scenario's\n"
     "                            <checkpoint_interval_wall_s>, 1800)\n"
     "  --checkpoint-every-sim S  a checkpoint every S s of simulated time (0: never)\n"
     "  --restart CHECKPOINT      continue a checkpointed run bit for bit, appending to its files\n"
     "Ctrl-C or SIGTERM write a checkpoint (OUT/checkpoint.ckpt) and exit with 130 or 143.\n"
     "progress goes to stdout: one updating line on a terminal, a plain line every 10 % (or every 30 s)\n"
     "when stdout is a file or a pipe\n"},
    {"check", "validate a scenario and its meshes without running it",
     "usage: icetank check SCENARIO.xml|NAME [--set PATH=VALUE ...]\n"
     "  reads the scenario, loads its meshes and floe file, builds the scene as `run` does, prints a summary\n"
     "  --set PATH=VALUE  override an element (or PATH@attribute) before reading, e.g.\n"
     "                    --set scene/ice/thickness_m=0.5\n"},
    {"info", "version, build type, execution space, thread count",
     "usage: icetank info [--threads N]\n"
     "  --threads N  thread count to report, 0..4096 (0: all hardware threads)\n"},
    {"mesh", "inspect an OBJ mesh, or write a parametric hull",
     "usage: icetank mesh inspect FILE.obj [--scale L]\n"
     "       icetank mesh hull TYPE [--PARAM VALUE ...] --out PREFIX\n"
     "  inspect: vertices, faces, closedness, volume, centre of volume, inertia, defects (exit 1 on a defect)\n"
     "  --scale L   length scale factor > 0 applied on load (default 1)\n"
     "  hull TYPE: box      --length_m --beam_m --draft_m --depth_m\n"
     "             ship     --length_m --beam_m --draft_m --depth_m [--stem_angle_deg 25]\n"
     "                      [--entrance_half_angle_deg 22.5] [--stern_length_fraction 0.15]\n"
     "                      [--transom_beam_fraction 0.7] [--bow_pieces 4]\n"
     "             wigley   --length_m --beam_m --draft_m --depth_m [--n_x 40] [--n_z 10] [--pieces 10]\n"
     "             cylinder --radius_m --draft_m --depth_m [--segments 32]\n"
     "             cone     --waterline_radius_m --cone_angle_deg --draft_m --depth_m [--segments 32]\n"
     "  --out PREFIX  writes PREFIX_fluid.obj and PREFIX_collision.obj (x forward, y to port, z up, z = 0 the\n"
     "                water line)\n"},
    {"field", "generate a scenario's ice field alone and draw it",
     "usage: icetank field SCENARIO.xml|NAME [--svg FIELD.svg] [--floes FLOES.txt] [--threads N] [--seed S]\n"
     "  generates the scenario's <ice_field>, prints its statistics\n"
     "  --svg FILE    SVG top view of the field\n"
     "  --floes FILE  the floes as a floe file (readable by <ice_field kind=\"file\">)\n"
     "  --threads N   worker threads, 0..4096 (0: all hardware threads)\n"
     "  --seed S      random seed, 0..2^64-1 (default: the scenario's)\n"},
    {"render", "top view of a result as PNG, an image sequence or an MP4 film",
     "usage: icetank render RESULT.h5 --time T --png FILE.png [--width PX] [--color generation|speed|id]\n"
     "                      [--speed-max V]\n"
     "       icetank render RESULT.h5 --every N --png FILE.png ...\n"
     "       icetank render RESULT.h5 --movie FILE.mp4 [--every N] [--fps F] ...\n"
     "  --time T       seconds >= 0; the snapshot nearest to T is drawn\n"
     "  --every N      (N >= 1) instead of --time: every Nth snapshot, as FILE_000000.png, FILE_000001.png, ...\n"
     "  --png FILE     the picture (or the sequence's name pattern)\n"
     "  --movie FILE   an MP4 film of every (Nth) snapshot through ffmpeg (Debian package ffmpeg): H.264,\n"
     "                 yuv420p, even dimensions (an odd last row or column is repeated)\n"
     "  --fps F        film frame rate, (0, 240] (default 25)\n"
     "  --width PX     image width, 8..20000 pixels (default 1200; the height follows the tank)\n"
     "  --color        floe colouring: generation (default), speed or id\n"
     "  --speed-max V  top of the speed colour scale [m/s] > 0 (default: each snapshot's maximum)\n"},
    {"view", "browser playback of a result on 127.0.0.1",
     "usage: icetank view RESULT.h5 [--port P] [--viewer-dir DIR] [--max-seconds S]\n"
     "  --port P          TCP port on 127.0.0.1, 0..65535 (default 8080; 0 picks a free one)\n"
     "  --viewer-dir DIR  the viewer page folder (default: $ICETANK_VIEWER_DIR, else the installed\n"
     "                    share/icetank/viewer beside the binary, else the source tree's apps/viewer;\n"
     "                    run `npm ci` in apps/viewer once to fetch three.js and h5wasm)\n"
     "  --max-seconds S   stop after S > 0 seconds (default: run until Ctrl-C or SIGTERM)\n"},
    {"sweep", "scenario sweeps (DP capability studies), also under mpirun",
     "usage: icetank sweep SWEEP.xml --out DIR [--jobs J] [--task N] [--dry-run] [--summary-only]\n"
     "                     [--retry-failed] [--quiet]\n"
     "  --out DIR        the sweep's folder: one sub-folder per run, summary.h5 and summary.csv\n"
     "  --jobs J         runs at a time on this machine, 1..4096 (default: cores / threads_per_run)\n"
     "  --task N         run only run N >= 0 (also SLURM_ARRAY_TASK_ID); collect with --summary-only\n"
     "  --dry-run        check the sweep and list its runs; run nothing\n"
     "  --summary-only   write DIR/summary.h5 and summary.csv from the run folders\n"
     "  --retry-failed   run again the runs that have a FAILED marker\n"
     "  --quiet          no progress lines\n"
     "under mpirun -n K: rank 0 hands out the runs to ranks 1..K-1\n"},
    {"scale", "convert a result file between model and full scale (Froude)",
     "usage: icetank scale RESULT.h5 --to full|model --out OUT.h5\n"
     "  a copy of RESULT.h5 at the other scale, by the lambda and water densities in its /scale group\n"
     "  (from <scene><full_scale>): lengths x lambda, time and speeds x sqrt(lambda), forces x lambda^3 r,\n"
     "  moments x lambda^4 r, with r = rho_full / rho_model; wall-clock timings are left as they are\n"
     "  --to full|model  the scale to convert to\n"
     "  --out OUT.h5     the converted file (not the input itself)\n"},
    {"help", "this list, or the help of one command",
     "usage: icetank help [COMMAND]\n"
     "  also: icetank COMMAND --help (or -h); icetank --version\n"},
};

}  // namespace

const std::vector<CommandHelp>& commandHelps() { return kHelps; }

const CommandHelp* findCommandHelp(const std::string& name) {
  for (const CommandHelp& h : kHelps)
    if (name == h.name) return &h;
  return nullptr;
}

std::string overallHelp() {
  std::string s = "usage: icetank COMMAND [ARGS]   (icetank help COMMAND, icetank COMMAND --help, icetank --version)\n\n"
                  "commands:\n";
  for (const CommandHelp& h : kHelps) {
    std::string name = h.name;
    name.resize(std::max<std::size_t>(name.size(), 8), ' ');
    s += "  " + name + "  " + h.summary + "\n";
  }
  return s;
}

std::vector<std::string> optionsInHelp(const std::string& text) {
  std::vector<std::string> found;
  for (std::size_t i = 0; i < text.size(); ++i) {
    // An option starts with '-' after a blank or an opening bracket and runs over letters, digits, '-', '_'.
    const bool starts = text[i] == '-' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '[' || text[i - 1] == '\n');
    if (!starts) continue;
    std::size_t j = i;
    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '-' || text[j] == '_')) ++j;
    const std::string name = text.substr(i, j - i);
    const bool has_letter = std::any_of(name.begin(), name.end(), [](char c) { return std::isalpha(static_cast<unsigned char>(c)); });
    if (has_letter && std::find(found.begin(), found.end(), name) == found.end()) found.push_back(name);
    i = j;
  }
  return found;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  // d[i][j]: distance of a[0..i) and b[0..j) (the words are command-line arguments: short).
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  // Leading dashes carry no information about which option was meant: "--thread" and "-thread" alike.
  const std::size_t letters = word.size() - std::min(word.find_first_not_of('-'), word.size());
  const std::size_t limit = std::min<std::size_t>(3, std::max<std::size_t>(1, letters / 3));
  std::string best;
  std::size_t best_d = limit + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < best_d) best = c, best_d = d;
  }
  return best;
}

}  // namespace icetank::cli
