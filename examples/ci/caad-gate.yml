# A GitHub Actions workflow that gates every pull request's checkpoint against main's with caad-sim.
# Copy it to .github/workflows/caad-gate.yml and set POLICY and the two checkpoint paths.
name: caad-sim gate
on:
  pull_request:

env:
  POLICY: my_planner.policy:make_policy   # your planner's factory (or `caad` for the CaAD reference model)
  ROUTES: mini54
  REPS: "3"

jobs:
  gate:
    runs-on: ubuntu-24.04
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0
          lfs: true                       # checkpoints kept with git LFS
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
          cache: pip
      # the CPU build of torch first, so that caad-sim's torch==2.13.0 does not pull a CUDA build
      - run: pip install torch==2.13.0 --index-url https://download.pytorch.org/whl/cpu && pip install -e .

      # SUMO networks that netconvert built on an earlier run (content-addressed, safe to share)
      - uses: actions/cache@v4
        with:
          path: ~/.cache/caad-sim
          key: caad-sim-nets-${{ runner.os }}-${{ hashFiles('**/pyproject.toml') }}
          restore-keys: caad-sim-nets-${{ runner.os }}-

      # main's checkpoint, scored once and kept until main's checkpoint or the caad-sim version changes
      - name: main's checkpoint
        # inside the workspace: hashFiles() and the cache only see files under it
        run: git worktree add .caad-base origin/${{ github.base_ref }}
      - id: baseline
        uses: actions/cache@v4
        with:
          path: results/base
          key: caad-base-${{ env.ROUTES }}-reps${{ env.REPS }}-${{ hashFiles('.caad-base/ckpt/**', 'pyproject.toml') }}
      - if: steps.baseline.outputs.cache-hit != 'true'
        run: caad-sim run --routes $ROUTES --reps $REPS --policy $POLICY --checkpoint .caad-base/ckpt --out results/base --quiet

      - name: this pull request's checkpoint
        run: caad-sim run --routes $ROUTES --reps $REPS --policy $POLICY --checkpoint ckpt --out results/new --quiet --rerun

      - name: gate   # exit 1 regression, 3 inconclusive (not enough evidence): either fails the job
        run: caad-sim compare results/base results/new --gate --out gate.md --junit gate.xml --json gate.json --rerun gate.rrd
      - if: always()   # the verdict on the run's own page too
        run: cat gate.md >> "$GITHUB_STEP_SUMMARY"

      - if: always()
        uses: actions/upload-artifact@v4
        with:
          name: caad-sim-gate
          path: |
            gate.*
            results/new
      - if: always()
        uses: mikepenz/action-junit-report@v4   # one check per route and per ability
        with:
          report_paths: gate.xml
      - if: always()
        uses: marocchino/sticky-pull-request-comment@v2
        with:
          path: gate.md
