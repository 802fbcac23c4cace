# The two commands of the README:
#   make demo   install what is missing, build, render the bundled sample into out/
#   make test   install what is missing, build, run every test
PREFIX ?= /usr/local
JOBS ?= $(shell nproc)

.PHONY: all deps build demo test test-sanitize install bench clean blender-addon

all: build

deps:
	@tools/install-deps.sh

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

demo: build
	@mkdir -p out
	build/bin/tsun render samples/li_river/li_river.yaml --progress percent --stats out/li_river.stats.json
	build/bin/tsun render samples/li_river/li_river_tsun.yaml -f 1 --progress percent
	build/bin/tsun render samples/karakoram/karakoram.yaml -f 1 --progress percent
	build/bin/tsun stroke samples/strokes/fig5_10_slanted.yaml -o out/fig5_10_slanted.exr --preview out/fig5_10_slanted.png
	build/bin/tsun stroke samples/strokes/fig5_6_vertical.yaml -o out/fig5_6_vertical.exr --preview out/fig5_6_vertical.png
	build/bin/tsun stroke samples/strokes/fig4_7_wet_in_wet.yaml -o out/fig4_7_wet_in_wet.exr --preview out/fig4_7_wet_in_wet.png
	build/bin/tsun stroke samples/strokes/flying_white.yaml -o out/flying_white.exr --preview out/flying_white.png
	for paper in hsuan silk sized; do build/bin/tsun drop --paper $$paper -o out/drop_$$paper.exr --preview out/drop_$$paper.png; done
	build/bin/tsun paint2d samples/paint2d/altai.yaml -o out/altai.exr --preview out/altai.jpg --mesh out/altai_mesh.png

test: build
	ctest --preset release -j $(JOBS)

# The sanitizer build (clang 14, build-sanitize/): ASan + UBSan without recovery, with
# float-cast-overflow, and _GLIBCXX_ASSERTIONS. The tests of `make test` run under it but the
# 1080p looks and the Slurm shot (ctest, with the sanitize test preset's filter, ASAN_OPTIONS and
# UBSAN_OPTIONS; docs/building.md says why), then each libFuzzer target for
# FUZZ_SECONDS, two at a time. (`make test`'s release build has _GLIBCXX_ASSERTIONS too.)
# .ci/run runs it after `make test` (docs/building.md has the times).
FUZZ_SECONDS ?= 60
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
test-sanitize: deps
	@tools/install-deps.sh clang-14 libclang-rt-14-dev
	@cmake --preset sanitize >/dev/null
	@cmake --build --preset sanitize -j $(JOBS)
	ctest --preset sanitize -j $(JOBS)
	$(SANITIZE_ENV) FUZZ_JOBS=$(JOBS) tools/run-fuzzers.sh build-sanitize/bin $(FUZZ_SECONDS)

install: build
	cmake --install build --prefix $(PREFIX)

# One table of the whole command, stage by stage, at three sizes and three subdivision levels,
# with 1 against 2 threads, Blender Freestyle's outlines (installs Blender) and the diffusion's
# bandwidth against a copy, its byte count checked by cachegrind (installs valgrind); kept in
# bench/out/table.md and bench/out/history.jsonl. About fifteen minutes; BENCH_ARGS=--quick
# skips 4K, level 2 and cachegrind. The stage benchmarks run alone too:
# build/bin/tsun_bench_{brush,diffusion,outline,painting,prepare}, bench/freestyle/compare.sh.
bench: build
	@tools/install-deps.sh blender time valgrind  # /usr/bin/time: the whole command and its peak memory
	bench/table.py $(BENCH_ARGS)

# The Blender add-on as a zip Blender installs (Edit > Preferences > Add-ons > Install...).
blender-addon:
	@mkdir -p out
	rm -rf pipeline/blender/tsun_addon/__pycache__ out/tsun_addon.zip
	cd pipeline/blender && python3 -m zipfile -c ../../out/tsun_addon.zip tsun_addon
	@echo "wrote out/tsun_addon.zip"

clean:
	rm -rf build build-sanitize out
