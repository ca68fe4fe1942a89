# anthroplan: the two set-up commands (README) and a few helpers. Everything builds into build/.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: setup build viewer demo test bench experiments clean
PROFILE ?= quick

setup:
	@bash scripts/setup.sh

$(BUILD)/CMakeCache.txt: | setup
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: setup $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j$(JOBS)

# The web viewer (viewer/): three.js from npm, bundled into one page, $(BUILD)/viewer/index.html.
viewer: setup
	cd viewer && npm ci --no-audit --no-fund --loglevel=error
	node viewer/build.mjs $(BUILD)/viewer

# The main job: checks every shipped problem and the MotionBenchMaker sets, plans and smooths every shipped problem.
demo: build viewer
	bash scripts/demo.sh $(BUILD)

test: build viewer
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

bench: build
	$(BUILD)/bench/anthroplan_bench --benchmark_min_time=0.5 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
	$(BUILD)/bench/anthroplan_cspace_bench
	$(BUILD)/bench/anthroplan_planner_bench

# A sweep (experiments/$(PROFILE).yaml: quick by default, PROFILE=full for the paper's), resumable; every solved
# record replayed by the exact backend (anthroplan verify: fails the target when one does not hold; verified.txt);
# then its table, its OMPL benchmark logs (ompl_logs/, for Planner Arena) and its success plot (success.png, .pdf).
experiments: build
	/usr/bin/python3 experiments/run_sweep.py experiments/$(PROFILE).yaml --anthroplan $(BUILD)/anthroplan
	/usr/bin/python3 experiments/verify_records.py out/experiments/$(PROFILE)/records.jsonl --anthroplan $(BUILD)/anthroplan --build-dir $(BUILD) --jobs $(JOBS) > out/experiments/$(PROFILE)/verified.txt || { cat out/experiments/$(PROFILE)/verified.txt; exit 1; }
	@tail -1 out/experiments/$(PROFILE)/verified.txt
	/usr/bin/python3 analysis/sweep_table.py out/experiments/$(PROFILE)/records.jsonl -o out/experiments/$(PROFILE)/table.md
	/usr/bin/python3 experiments/ompl_benchmark_logs.py out/experiments/$(PROFILE)/records.jsonl --sweep experiments/$(PROFILE).yaml -o out/experiments/$(PROFILE)/ompl_logs
	/usr/bin/python3 analysis/success_plot.py out/experiments/$(PROFILE)/records.jsonl --title "$(PROFILE) sweep" -o out/experiments/$(PROFILE)/success.png
	@echo "table: out/experiments/$(PROFILE)/table.md"

# The paper (paper/main.tex): TeX Live from Debian where missing (scripts/debian-packages-paper.txt); the ablation
# sweeps experiments/ablations/$(PROFILE)/*.yaml (quick by default, a few minutes; PROFILE=paper for the paper's,
# 1.5 hours), resumable, records in out/ablations/$(PROFILE)/NAME/, first restored from the records kept in
# results/ablations/$(PROFILE)/ where there are (the paper profile's: then no run is redone); every table and
# figure regenerated from the records into paper/generated/; then latexmk: out/paper/main.pdf.
.PHONY: paper
paper: build
	@bash scripts/setup.sh scripts/debian-packages-paper.txt
	/usr/bin/python3 experiments/archive_records.py restore $(PROFILE) --if-missing
	/usr/bin/python3 experiments/run_ablations.py $(PROFILE) --anthroplan $(BUILD)/anthroplan --jobs $(JOBS)
	/usr/bin/python3 analysis/paper_artifacts.py $(PROFILE) --anthroplan $(BUILD)/anthroplan
	cd paper && latexmk -pdf -interaction=nonstopmode -halt-on-error -outdir=../out/paper main.tex
	@echo "paper: out/paper/main.pdf"

clean:
	rm -rf $(BUILD)
