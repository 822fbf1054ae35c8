# The two commands of the README, and their parts.
#   make demo   install what is missing, build, run the main job on its embedded input
#   make test   install what is missing, build, run every test; prints "N passed, N failed"

.PHONY: all demo test build deps format clean

all: build

deps:
	bash scripts/install_dependencies.sh

build: deps
	bash scripts/build.sh

demo: build
	bash scripts/run_demo.sh

test:
	bash scripts/run_tests.sh

format:
	git ls-files '*.cpp' '*.h' | xargs clang-format -i

clean:
	rm -rf build
