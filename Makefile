# The two commands of the README:
#   make demo   install what is missing, build, render the bundled sample into out/
#   make test   install what is missing, build, run every test
PREFIX ?= /usr/local
JOBS ?= $(shell nproc)

.PHONY: all deps build demo test install bench clean

all: build

deps:
	@tools/install-deps.sh

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

demo: build
	@mkdir -p out
	build/bin/tsun render samples/li_river/li_river.yaml --progress percent --stats out/li_river.stats.json

test: build
	ctest --preset release -j $(JOBS)

install: build
	cmake --install build --prefix $(PREFIX)

# The outline benchmark and the side-by-side with Blender's Freestyle (installs Blender).
bench: build
	@tools/install-deps.sh blender
	bench/freestyle/compare.sh

clean:
	rm -rf build out
