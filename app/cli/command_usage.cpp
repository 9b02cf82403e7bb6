#include "app/cli/command_usage.h"

#include <cstdio>

#include "app/cli/exit_codes.h"
#include "app/scene/nearest_word.h"

namespace saw {

namespace {

const std::vector<CommandUsage> kCommands = {
    {"run", "sawtooth run SCENE.yaml [--out DIR] [--set key.path=value]... [--no-render] [--quiet] [--force]\n"
            "       [--log FILE]\n"
            "       sawtooth run SCENE.yaml --resume DIR | --extend DURATION DIR | --out DIR --continue",
     "  Simulates one scene and writes series.csv, run.json, particle states, checkpoint.bin and, unless\n"
     "  --no-render, movie.mp4, snapshots and plots.\n"
     "  --out DIR              output folder (default: the scene's output.dir, else outputs/<scene name>/)\n"
     "  --force                replace the run files a folder holds (otherwise such a folder is refused)\n"
     "  --resume DIR           continue the interrupted run in DIR from its checkpoint, to its end\n"
     "  --extend DURATION DIR  continue the finished run in DIR for DURATION more (e.g. 30s), appending\n"
     "  --continue             with --out DIR: nothing to do if DIR holds this run completed; resume DIR\n"
     "                         if it holds an unfinished run of this scene; else start afresh there (for\n"
     "                         job scripts: resubmitting is safe)\n"
     "  --set key.path=value   override one scene key, validated like the file; repeatable, e.g.\n"
     "                         --set solver.dt=2e-6 --set \"drive.frequency=10 Hz\" --set species[1].restitution=0.9\n"
     "  --no-render            no movie, snapshots or plots (output.render: false)\n"
     "  --quiet                only warnings and errors on stderr\n"
     "  --log FILE             append every line (progress and the final line too, even with --quiet) to FILE\n"},
    {"check", "sawtooth check SCENE.yaml [--set key.path=value]... [--tolerance NAME=VALUE]... [--evidence FILE]",
     "  Validates the scene and prints what a run would face: the contact time and steps per collision\n"
     "  of every contact type, Gamma, the bead count, warnings, and a run time estimated from a short\n"
     "  timed burst of the scene's own steps. Exit 2 when the scene is invalid or a run would be refused.\n"
     "  --set key.path=value   override one scene key, as for run; repeatable\n"
     "  --tolerance NAME=VALUE the cheapest numerical setting whose NAME (q, t90, dx; exit_rate, q_exit for\n"
     "                         a scene with open gates) lies within VALUE of the real-moduli reference for\n"
     "                         this kind of scene, from the observable trade-off study; repeatable\n"
     "  --evidence FILE        that study's evidence (default docs/tradeoff/observables/evidence.json)\n"},
    {"sweep",
     "sawtooth sweep SCENE.yaml [--jobs N] [--out DIR] [--slurm FILE] [--parallel FILE] [--dry-run]\n"
     "    [--slurm-time T] [--slurm-mem M] [--aggregate-only] [--include-incomplete] [--quick] [--quiet]\n"
     "    [--records DIR] [--set key.path=value]...\n"
     "       sawtooth sweep --aggregate-only --out DIR [--include-incomplete] [--records DIR]",
     "  Runs the scene's top-level 'sweep:' block as parallel, resumable runs, e.g.\n"
     "    sweep: {vary: {container.asymmetry: [0, 0.25, 0.5]}, seeds: 3, average_from: 5 s}\n"
     "  (seeds: a list, or a count N for 1..N; linked keys: NAME: {keys: [k1, k2], values: [...]};\n"
     "  species[*] stands for every species; quick: {...} overrides for --quick; set: [k=v] for all runs).\n"
     "  Runs go to DIR/<key=value>_seed<s> (each with its log.txt); finished runs are reused; DIR/aggregate.csv\n"
     "  collects <q>_t over [average_from, end], final q, dx_cm, q_exit and run time of the completed runs.\n"
     "  --jobs N               runs at once (default: the number of cores)\n"
     "  --out DIR              sweep folder (default outputs/<scene file name>-sweep)\n"
     "  --records DIR          keep a small record of each completed run in DIR/<run folder>.json (its\n"
     "                         aggregate.csv row, scene hash and commit), to commit: a recorded run of the\n"
     "                         same scene hash is not run again and stands for its folder in aggregate.csv,\n"
     "                         so the sweep resumes in a checkout without outputs/\n"
     "  --slurm FILE           write a Slurm array job for the runs instead of running them (resubmitting\n"
     "                         it is safe: finished runs are skipped, interrupted ones continue)\n"
     "  --slurm-time T         the tasks' --time (default: the estimate of `check`, x3, at least 10 min)\n"
     "  --slurm-mem M          the tasks' --mem, e.g. 2G (default: from the bead count, with a margin)\n"
     "  --parallel FILE        write a GNU parallel job list for the runs instead of running them\n"
     "  --dry-run              print each run's command line (finished ones marked) and run nothing\n"
     "  --aggregate-only       run nothing; write aggregate.csv from the run folders and the plan frozen in\n"
     "                         DIR (a SCENE.yaml given must plan the same sweep); exit 3 naming the runs\n"
     "                         that are missing or did not complete\n"
     "  --include-incomplete   keep the means of runs that did not complete (truncated series) in aggregate.csv\n"
     "  --quick                apply the sweep block's quick: overrides (a smoke version)\n"
     "  --quiet                no per-run progress lines\n"
     "  --set key.path=value   override one scene key in every run; repeatable; sweep.seeds,\n"
     "                         sweep.average_from and sweep.render change the sweep block itself\n"},
    {"figures",
     "sawtooth figures [--quick] [--only fig5[,fig8]] [--jobs N] [--out DIR] [--report FILE] [--scenes DIR]\n"
     "    [--compose-only] [--docs-figures DIR] [--set key.path=value]... [--claims FILE]",
     "  Runs (or reuses) the sweeps of scenes/fig*.yaml that the figures need and writes DIR/fig2.png ...\n"
     "  fig8.png, fig2b.mp4, fig2c.mp4, fig8.mp4, the reproduction report and its twin (.json).\n"
     "  --quick                a < 10 minute smoke version at the fast setting; its verdicts are not evidence\n"
     "  --only LIST            only these figures, comma-separated (fig2 ... fig8)\n"
     "  --jobs N               runs at once (default: the number of cores)\n"
     "  --out DIR              output folder (default outputs/paper, with --quick outputs/paper-quick)\n"
     "  --report FILE          the report (default REPRODUCTION.md for a full run of every figure,\n"
     "                         else DIR/REPRODUCTION.md)\n"
     "  --scenes DIR           where the figure scenes are (default scenes/, else the source tree's)\n"
     "  --compose-only         run nothing; redraw the figures and the report from the run folders\n"
     "  --docs-figures DIR     also write compact copies (<= 1600 px wide) of the images there and link\n"
     "                         them from the report (default docs/figures for the full REPRODUCTION.md)\n"
     "  --set key.path=value   override a key in every figure scene (repeatable; validated like the file, an\n"
     "                         unknown key is refused); recorded in each sweep_scene.json and in the report;\n"
     "                         sweep.seeds, sweep.average_from and sweep.render change every figure's sweep\n"
     "  --claims FILE          the claims and their rules (default scenes/claims.yaml)\n"},
    {"sensitivity",
     "sawtooth sensitivity [PLAN.yaml] [--out DIR] [--jobs N] [--quick] [--resume] [--only PARAM,...]\n"
     "    [--dry-run] [--report FILE] [--report-only] [--scenes DIR] [--records DIR]",
     "  How the paper's claims depend on what it leaves unstated: each parameter of PLAN.yaml (default\n"
     "  scenes/sensitivity.yaml) changed one at a time around paper_common, then the plan's crossed pairs; each\n"
     "  point is the figure runs its claims need, in DIR/<param>=<value>/, decided by the rules of\n"
     "  REPRODUCTION.md. A point whose values the scene reader refuses is reported as not run, with the reason.\n"
     "  A point whose runs are all complete is recorded at once (its verdicts and statistics, a few hundred\n"
     "  bytes, in the records folder): a recorded point is not run again while its runs' scenes are the plan's,\n"
     "  so a study continues in a checkout without the run folders of the earlier ones.\n"
     "  --out DIR              study folder (default outputs/sensitivity, with --quick outputs/sensitivity-quick)\n"
     "  --jobs N               runs at once (default: the number of cores)\n"
     "  --quick                the plan's quick: setting (a smoke test of the machinery, not evidence)\n"
     "  --resume               continue the study in DIR: finished runs are reused, interrupted ones resumed\n"
     "                         (without it an existing study in DIR is refused)\n"
     "  --only LIST            only these parameters, comma-separated (and the crosses of two of them)\n"
     "  --dry-run              print every run (done or to run) and the CPU-hour estimate of `check`; runs\n"
     "                         nothing (writes only DIR/scenes, the study's copy of the figure scenes)\n"
     "  --report FILE          the report (default docs/SENSITIVITY.md, with --quick DIR/SENSITIVITY.md); its\n"
     "                         plots go to the folder sensitivity/ next to it\n"
     "  --report-only          run nothing; write the report from the runs and records that exist\n"
     "  --scenes DIR           where the figure scenes are (default scenes/, else the source tree's)\n"
     "  --records DIR          the point records (default: sensitivity/points next to the report)\n"},
    {"validate",
     "sawtooth validate liggghts [--quick] [--jobs N] [--out DIR] [--report FILE] [--seeds K] [--duration T]\n"
     "    [--scene FILE] [--sizes 500,1000,2000,4000] [--speed-steps S] [--no-speed] [--speed-only]\n"
     "    [--report-only] [--from-records] [--set key.path=value]...",
     "  Cross-validates Sawtooth against LIGGGHTS on matched physics (scenes/validation/matched.yaml: Hertz-\n"
     "  Mindlin, LIGGGHTS damping, the same moduli, dt, friction and settled beads in both codes): head-on\n"
     "  restitution of every pair and bead-wall pair, the oblique rebound on a flat wall, a bead rolling\n"
     "  with the epsd2 rolling spring, the settled bed,\n"
     "  q(t) and dx_cm(t) of horizontal and vertical shaking at kappa = 0 and 0.5 over seeds, the paper's\n"
     "  Haff-Werner/Kondic laws against Mindlin (Sawtooth), and the speed of both codes on 1 and 2 cores.\n"
     "  Each quantity gets a verdict by a rule fixed in advance (a margin: the smallest difference that\n"
     "  matters); the report is docs/VALIDATION.md with its twin VALIDATION.json, every value it uses seed by\n"
     "  seed in docs/validation/records/validation.json. Finished runs in both codes are reused by their\n"
     "  scene hash: rerunning continues the study.\n"
     "  --quick                3 seeds of 5 s and 3000 speed steps: a reduced study, not the full one\n"
     "  --jobs N               runs at once (default: the number of cores)\n"
     "  --out DIR              study folder (default outputs/validation; quick and full runs share it)\n"
     "  --report FILE          the report (default docs/VALIDATION.md, with --quick DIR/VALIDATION.md); its\n"
     "                         plots go to the folder validation/ next to it\n"
     "  --seeds K              seeds per case (default 3)\n"
     "  --duration T           seconds of shaking per run (default 20s)\n"
     "  --scene FILE           the matched scene (default scenes/validation/matched.yaml)\n"
     "  --sizes LIST           bead counts of the speed comparison (default 500,1000,2000,4000)\n"
     "  --speed-steps S        steps per speed measurement (default 5000)\n"
     "  --no-speed             skip the speed comparison\n"
     "  --speed-only           only the impacts and the speed comparison (e.g. at normal priority, before\n"
     "                         the long runs at low priority); the report from the runs that exist\n"
     "  --report-only          run nothing; write the report from the runs that exist (importing the\n"
     "                         LIGGGHTS runs that finished after the study stopped)\n"
     "  --from-records         run nothing, read no run: judge the records beside the report again and\n"
     "                         rewrite the report and its twin (the plots stay as they are)\n"
     "  --set key.path=value   override a key of the matched scene in every run of both codes (repeatable)\n"},
    {"tradeoff", "sawtooth tradeoff [SCENE.yaml] [--quick] [--out DIR] [--resume] [--docs-figures DIR]\n"
                 "sawtooth tradeoff observables [--run] [--jobs N] [--settings A,B] [--scenes A,B] [--out DIR]\n"
                 "    [--records DIR] [--docs FILE] [--docs-figures DIR] [--quick]",
     "  The speed-against-accuracy study: every candidate setting (integrator, steps per collision,\n"
     "  stiffness cap) against a converged reference; writes DIR/tradeoff.csv, tradeoff.md, pareto.png and\n"
     "  the cell cache DIR/cells/. Without SCENE.yaml the base is the paper's materials in a 6-tooth cell.\n"
     "  --quick                a < 2 minute smoke version (40 beads, 0.03 s, five candidates)\n"
     "  --out DIR              output folder (default outputs/tradeoff, with --quick outputs/tradeoff_quick)\n"
     "  --resume               reuse the cells already measured in DIR/cells/\n"
     "  --docs-figures DIR     also write a compact copy (<= 1600 px wide) of pareto.png there (the\n"
     "                         report docs/TRADEOFF.md links docs/figures/pareto.png)\n"
     "  observables: the same trade-off on the paper's observables (<q>_t, t90, <dx_cm>_t, exit rate, q of\n"
     "  the exits): each numerical setting runs scenes/tradeoff/*.yaml over 3 seeds, one records folder per\n"
     "  scene and setting (default docs/tradeoff/observables), compared with the real-moduli reference.\n"
     "  Writes DIR/observables.md, observables.csv, observables.json, observables_pareto.png and\n"
     "  RECORDS/evidence.json (the JSON again, where `check --tolerance` reads it).\n"
     "  --run                  run what the plan still lacks first (else: report on the records)\n"
     "  --settings, --scenes   which of the plan's settings and scenes --run runs (comma lists)\n"
     "  --docs FILE            rewrite FILE's section between <!-- observables:begin --> and :end -->\n"},
    {"bench",
     "sawtooth bench [--json] [--threads N] [--steps S] [--integrator verlet|gear5] [--planar]\n"
     "    [--sizes 500,1000,2000,4000]\n"
     "sawtooth bench --against liggghts [--sizes LIST] [--steps S] [--rounds R] [--out DIR] [--scene FILE]\n"
     "    [--set key.path=value]...\n"
     "sawtooth bench --scale [--sizes 1000,10000,100000,1000000] [--steps S] [--threads N] [--gap G] [--json]",
     "  Particle-steps per second (per wall second and per CPU second) and the share of each stage on\n"
     "  the LIGGGHTS peer scene (10 teeth, 43 cm, 6.6 mm gap, half steel / half plastic, dt = 1e-5 s).\n"
     "  --json                 one JSON object per size instead of the table\n"
     "  --threads N            solver threads (default 1)\n"
     "  --steps S              measured steps per size (default 10000)\n"
     "  --integrator NAME      verlet (default) or gear5\n"
     "  --planar               the planar model (no plate contacts, no z integration)\n"
     "  --sizes LIST           bead counts, comma-separated (default 500,1000,2000,4000)\n"
     "  --against liggghts     the same scene exported to LIGGGHTS (Debian liggghts, openmpi-bin) and both\n"
     "                         codes stepped from the same settled beads, interleaved round by round: LIGGGHTS\n"
     "                         on 1 and 2 ranks, Sawtooth on 1 and 2 threads; every round, the medians and\n"
     "                         the ratios (docs/PERFORMANCE.md)\n"
     "  --rounds R             with --against: interleaved rounds (default 3)\n"
     "  --out DIR              with --against: the exports and logs (default outputs/bench-liggghts)\n"
     "  --set key.path=value   with --against: a scene key on top of the bench scene, for both codes\n"
     "                         (e.g. model.tangential=mindlin; repeatable)\n"
     "  --scene FILE           with --against: this scene instead of the bench scene, in its own cell, at\n"
     "                         its own bead count (--sizes: these totals, split between its first two species)\n"
     "  --scale                time per particle-step and memory per bead at N = 10^3 ... 10^6 (default\n"
     "                         sizes) in the bench cell widened with N, 200 steps (default) after 0.02 s of\n"
     "                         falling from the lattice (docs/PERFORMANCE.md)\n"
     "  --gap G                with --scale: a layered (3D) box of gap G (>= 12 mm), 10 teeth per\n"
     "                         2000 x G / 6.6 mm beads (docs/SCALE_OUT.md)\n"},
    {"bench-observers", "sawtooth bench-observers [--sizes 500,2000] [--rounds R]",
     "  Microseconds per call of a time step, a series sample, its bed-state columns, a coarse-grained field\n"
     "  frame and its files on the bench scene, medians of R interleaved rounds (default 15), and each\n"
     "  observer's share of the steps between its calls.\n"
     "  --sizes LIST           bead counts, comma-separated (default 500,2000)\n"
     "  --rounds R             interleaved rounds (default 15)\n"},
    {"bench-render", "sawtooth bench-render [--json]",
     "  Frames per second of rendering alone and of rendering + H.264 encoding at 1280 x 720 for 500,\n"
     "  2000 and 8000 beads, and the cost of each supersampling factor.\n"
     "  --json                 JSON instead of the table\n"},
    {"render",
     "sawtooth render STATE.csv --scene SCENE.yaml --out FILE.png [--width W] [--height H]\n"
     "    [--frame lab|container] [--time T] [--supersample N] [--no-caption] [--set key.path=value]...",
     "  Draws a saved particles_*.csv without simulating.\n"
     "  --scene SCENE.yaml     the scene the state belongs to (required)\n"
     "  --out FILE.png         the picture (required)\n"
     "  --width W, --height H  picture size in pixels (default: the scene's output settings)\n"
     "  --frame lab|container  lab (default: the container displaced by X(t)) or the container frame\n"
     "  --time T               simulated time [s] for the gates and X(t) (default: the t in\n"
     "                         particles_<t>.csv, else 0)\n"
     "  --supersample N        draw at N x the size and filter down, for anti-aliasing (default 2)\n"
     "  --no-caption           no captions (time, scene) on the picture\n"
     "  --set key.path=value   override one scene key; repeatable\n"},
    {"plot",
     "sawtooth plot SERIES.csv [MORE.csv]... --y COLUMN --out FILE.png|.svg|.pdf [--x COLUMN] [--err COLUMN]\n"
     "    [--labels a,b,...] [--title T]",
     "  Any series.csv column against another, several runs overlaid; or a sweep's aggregate.csv: --y any of\n"
     "  its columns against --x (default: the swept parameter), mean +- standard deviation over the seeds of\n"
     "  the completed runs, one curve per file (aggregate and series files cannot be mixed).\n"
     "  --y COLUMN             the column to plot (required)\n"
     "  --out FILE             the plot; PNG, SVG or PDF by extension (required)\n"
     "  --x COLUMN             the abscissa (default t)\n"
     "  --err COLUMN           +- error bar sizes from this column (sweep tables)\n"
     "  --labels a,b,...       one legend label per file\n"
     "  --title T              plot title\n"},
    {"exits",
     "sawtooth exits RUN_DIR [MORE_DIR]... --out DIR [--from T] [--bin S] [--title T] [--claims FILE]",
     "  The exit streams of continuous separation from the runs' exits.csv (a run whose gates open): the\n"
     "  exit rate and purity of each gate's stream against time, for all beads and for the inlet-born ones,\n"
     "  the residence-time distribution of the inlet-born beads per species, and over [T, end] the rates,\n"
     "  purities, q of the exit streams (eq. 4), inlet-born share and mean residence times, as mean +- SE\n"
     "  over the runs (DIR/exit_streams.md and .csv; DIR/exit_rate.png, purity.png, residence.png).\n"
     "  --out DIR              where the plots and tables go (required)\n"
     "  --from T               the start of the steady window [s] (default: the gates' opening)\n"
     "  --bin S                the bin of the plots against time and of the residence times [s] (default 5)\n"
     "  --title T              the plots' title (default: Exit streams)\n"
     "  --claims FILE          judge the paper's claims on continuous separation (steady_state,\n"
     "                         final_value_immediately) by this file's rules, for all beads and for the\n"
     "                         inlet-born ones (default scenes/claims.yaml, when it exists)\n"},
    {"map",
     "sawtooth map AGGREGATE.csv [MORE.csv]... --x COLUMN --y COLUMN --value COLUMN --out FILE.png|.svg|.pdf\n"
     "    [--labels a,b,...] [--title T] [--x-unit U] [--y-unit U] [--value-scale F] [--value-label L]\n"
     "    [--gamma G,...] [--speed V,...] [--mark X,Y[,LABEL]]... [--table FILE.md] [--classes FILE.md]",
     "  A colour map of a sweep over two of its axes (a phase diagram): --value's mean over the seeds of the\n"
     "  completed runs in each cell of the --x by --y grid, written in the cell; one panel per file, on one\n"
     "  colour scale (symmetric about 0, white at 0, for a signed value) with a colour bar. A .png is also\n"
     "  written as an .svg beside it.\n"
     "  --x, --y COLUMN        swept columns holding numbers: the SI columns (drive.frequency_Hz,\n"
     "                         drive.amplitude_m) for values with units (required)\n"
     "  --value COLUMN         the mapped column: q_mean, dx_cm_mean, dy_cm_mean, t90_s, ... (required)\n"
     "  --out FILE             the map; PNG, SVG or PDF by extension (required)\n"
     "  --labels a,b,...       one panel title per file (default: the file names)\n"
     "  --title T              the map's title\n"
     "  --x-unit U, --y-unit U show an SI column in this unit (cm for an amplitude in m)\n"
     "  --value-scale F        multiply the values by F (100: metres to centimetres)\n"
     "  --value-label L        the colour bar's label with its unit (default: the column)\n"
     "  --gamma G,...          lines of constant Gamma = A (2 pi f)^2 / g (x a frequency, y an amplitude)\n"
     "  --speed V,...          lines of constant peak drive speed 2 pi f A = V [m/s] (the same axes)\n"
     "  --mark X,Y[,LABEL]     a ring at a point, written as the sweep writes values (15 Hz,0.5 cm,Fig. 2);\n"
     "                         repeatable\n"
     "  --table FILE.md        the cells' mean +- SD (n) as a Markdown table, one per file\n"
     "  --classes FILE.md      each cell's segregation state (separates, layered, neither) from the seeds'\n"
     "                         q_mean, dx_cm_mean and dy_cm_mean with their 95 % intervals\n"
     "                         (docs/PHASE.md), one table per file\n"},
    {"field",
     "sawtooth field RUN_DIR[+RUN_DIR]... [MORE_DIR]... --out FILE.png|.svg|.pdf [--quantity Q]\n"
     "    [--file NAME] [--labels a,b,...] [--title T] [--min-packing F] [--arrow-key MM_PER_S]",
     "  Maps of the coarse-grained fields of runs with output.fields (docs/OBSERVABLES.md): a colour map\n"
     "  with its colour bar, the container outline and velocity arrows, one panel per run folder. A\n"
     "  panel of several runs joined by '+' (seed1+seed2+seed3) draws their node-wise mean: velocities\n"
     "  and temperatures weighted by each run's density, other columns plain means.\n"
     "  --out FILE             the map; PNG, SVG or PDF by extension (required)\n"
     "  --quantity Q           speed (default; with arrows), vx, vy, packing_fraction, concentration,\n"
     "                         granular_temperature, density, species (heavy and light packing fractions\n"
     "                         side by side), or any column of the field file\n"
     "  --file NAME            the field file in RUN_DIR/fields (default fields_mean.csv, the time average)\n"
     "  --labels a,b,...       one panel title per run folder (default: the folder names)\n"
     "  --title T              the map's title\n"
     "  --min-packing F        velocity and temperature only where the packing fraction >= F (default 0.1)\n"
     "  --arrow-key V          the speed of the key arrow in mm/s (default: a round value near half the\n"
     "                         fastest arrow)\n"},
    {"panel",
     "sawtooth panel A.png B.png ... --out FILE.png [--cols N] [--letters] [--gap PIXELS]\n"
     "    [--labels \"a;b;...\" | --label A --label B ...]",
     "  A grid of images (snapshots of Fig. 2, Fig. 5).\n"
     "  --out FILE.png         the panel (required)\n"
     "  --cols N               images per row (default 3)\n"
     "  --letters              panel letters (a), (b), ...\n"
     "  --gap PIXELS           space between and around the images, 0..1000 (default 8)\n"
     "  --labels \"a;b;...\"     one label per image, in a band above it (separated by ';')\n"
     "  --label TEXT           the next image's label; repeatable (instead of --labels)\n"},
    {"compare", "sawtooth compare A.png B.png [--tolerance N] [--threshold T] [--diff DIFF.png]",
     "  Visual regression of two images. Exit 0 when they match, 1 when they differ beyond the tolerance.\n"
     "  --tolerance N          pixels allowed to differ (default 8)\n"
     "  --threshold T          per-channel difference, 0..255, that makes a pixel differ (default 48)\n"
     "  --diff DIFF.png        write an image of the differing pixels\n"},
    {"keys", "sawtooth keys [--markdown] [--regress | --sensitivity | --claims]",
     "  Lists every scene key with its Scene member, type, unit, allowed values and default, one per line\n"
     "  (tab-separated), from the table the scene reader uses; the `sweep:` block's keys among them.\n"
     "  --markdown             the key reference as Markdown (the text of docs/SCENES.md)\n"
     "  --regress              the keys of a regression suite file instead (with --markdown: the text of\n"
     "                         docs/REGRESS_SUITE.md)\n"
     "  --sensitivity          the keys of a sensitivity plan file instead (with --markdown: the text of\n"
     "                         docs/SENSITIVITY_PLAN.md)\n"
     "  --claims               the keys of the claims file instead (with --markdown: the text of\n"
     "                         docs/CLAIMS_FILE.md)\n"},
    {"export", "sawtooth export liggghts SCENE.yaml --out DIR [--set key.path=value]... [--slurm FILE [--ranks N]\n"
               "    [--slurm-time T]]",
     "  Writes the scene as LIGGGHTS 3.8 input into DIR: in.sawtooth (the deck), initial_state.data (the\n"
     "  beads the drive starts from, settled by Sawtooth for solver.settle_time; as read with\n"
     "  initial_state.skip_settling), STL meshes of the base, end walls, gate panels, plates and lid, and\n"
     "  sawtooth_export.json. Run it with the line the command prints: cd DIR && liggghts -in in.sawtooth\n"
     "  -var nsteps N (or mpirun -np 2 ..., with --allow-run-as-root as root; a smaller N for a shorter\n"
     "  run); it writes DIR/dump.<step>.liggghts. Settings\n"
     "  LIGGGHTS cannot express are mapped to the nearest law and listed in the output and the deck\n"
     "  (docs/LIGGGHTS.md).\n"
     "  --out DIR              the folder for the deck and its files (required)\n"
     "  --set key.path=value   override one scene key, as for run; repeatable\n"
     "  --slurm FILE           also write a Slurm job that runs the deck on N MPI ranks (absolute paths;\n"
     "                         --time estimated from the particle-steps; docs/LIGGGHTS.md)\n"
     "  --ranks N              the job's MPI ranks (default 2)\n"
     "  --slurm-time T         the job's --time instead of the estimate (e.g. 4:00:00)\n"},
    {"import",
     "sawtooth import liggghts DUMP_PATTERN_OR_DIR --scene SCENE.yaml --out DIR [--set key.path=value]...\n"
     "    [--scene-mismatch-ok]",
     "  Turns LIGGGHTS dumps (a folder's dump.* files, a pattern such as 'out/dump.*.liggghts', or one\n"
     "  file) into DIR/series.csv and DIR/run.json: q, dx_cm and the counts in the container frame, one row\n"
     "  per dump, so that plot, figures and compare read it like a Sawtooth run.\n"
     "  --scene SCENE.yaml     the scene the deck was exported from (required; the same --set options).\n"
     "                         The resolved scene must be the one in the export's sawtooth_export.json:\n"
     "                         each key that differs is named, and nothing is written\n"
     "  --out DIR              the folder for series.csv and run.json (required)\n"
     "  --set key.path=value   override one scene key, as for export; repeatable\n"
     "  --scene-mismatch-ok    import with a scene that differs from the export's; run.json lists the\n"
     "                         differences (scene_mismatch)\n"},
    {"regress",
     "sawtooth regress record SUITE.yaml --baseline DIR [--quiet]\n"
     "       sawtooth regress check SUITE.yaml --baseline DIR [--out REPORT_DIR] [--allow-stale]",
     "  Visual regression suites (docs/REGRESS.md). A suite lists cases: a scene with --set overrides, the\n"
     "  times to snapshot and the tolerances (images: the metric of compare; series.csv columns: the largest\n"
     "  deviation allowed; the final state hash: report or must_match).\n"
     "  record                 run every case; store its snapshots, series.csv and DIR/manifest.json (build,\n"
     "                         compiler and flags, thread counts, scene and state hashes, machine)\n"
     "  check                  rerun every case and compare with DIR: one line per case, and\n"
     "                         REPORT_DIR/report.html (baseline | new | difference, curves overlaid)\n"
     "  --baseline DIR         the baseline folder (required)\n"
     "  --out REPORT_DIR       check: the runs and the report (default outputs/regress/<suite name>)\n"
     "  --allow-stale          check: compare even when the baseline is stale\n"
     "  --quiet                record: no line per case\n"
     "  Exit codes: 0 all within tolerance (or recorded), 1 a case regressed, 2 bad input, 5 the baseline\n"
     "  is stale (recorded by another compiler, other flags or another thread count: re-record it).\n"},
};

std::vector<std::string> commandNames() {
  std::vector<std::string> names;
  for (const CommandUsage& c : kCommands) names.emplace_back(c.name);
  return names;
}

}  // namespace

const std::vector<CommandUsage>& commandUsages() { return kCommands; }

const CommandUsage* findCommandUsage(const std::string& name) {
  for (const CommandUsage& c : kCommands)
    if (name == c.name) return &c;
  return nullptr;
}

std::string usageText(const std::string& command) {
  const CommandUsage* c = findCommandUsage(command);
  if (!c) return {};
  return std::string("usage: ") + c->synopsis + "\n" + c->details;
}

int printUsage(const std::string& command) {
  std::printf("%s", usageText(command).c_str());
  return kExitOk;
}

std::string errorPrefix(const std::string& command) {
  return command.empty() ? "sawtooth: error: " : "sawtooth " + command + ": error: ";
}

int usageError(const std::string& command, const std::string& why) {
  std::fprintf(stderr, "%s%s\n\n%s", errorPrefix(command).c_str(), why.c_str(), usageText(command).c_str());
  return kExitBadInput;
}

std::string topLevelHelp() {
  std::string s = "sawtooth " SAWTOOTH_VERSION
                  " - DEM of steel/plastic beads in a shaken sawtooth Hele-Shaw cell\n\nusage:\n";
  for (const CommandUsage& c : kCommands) {
    s += "  ";
    // Continuation lines of a synopsis are indented under the command.
    for (const char* p = c.synopsis; *p; ++p) s += *p == '\n' ? std::string("\n  ") : std::string(1, *p);
    s += "\n";
  }
  s += "  sawtooth COMMAND --help | sawtooth help COMMAND   the full usage of one command\n"
       "  sawtooth help exit-codes [--markdown]              what each exit code means (docs/EXIT_CODES.md)\n"
       "  sawtooth --help | --version\n"
       "\n";
  s += exitCodesHelp();
  s += "outputs of run (default outputs/<scene name>/): run.json, series.csv, particles_final.csv,\n"
       "particles_<t>.csv, movie.mp4, q.png/.svg, dx_cm.png/.svg, snapshot_<t>.png\n"
       "model reference: docs/MODEL.md\n";
  return s;
}

std::string unknownCommandMessage(const std::string& word) {
  const std::vector<std::string> names = commandNames();
  const std::string near = nearestWord(word, names);
  std::string s = "unknown command '" + word + "'";
  if (!near.empty()) return s + "; did you mean '" + near + "'?";
  s += "; the commands are";
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : " ") + names[i];
  return s;
}

std::string unknownCommandText(const std::string& context, const std::string& word) {
  return errorPrefix(context) + unknownCommandMessage(word) + "\nsee `sawtooth --help`\n";
}

}  // namespace saw
