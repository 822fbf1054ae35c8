# The two commands of the README, and their parts.
#   make demo   install what is missing, build, run the main job on its embedded input
#   make test   install what is missing, build, run every test; prints "N passed, N failed"
#   make diagrams  regenerate the architecture diagrams (doc/architecture.md)

.PHONY: all demo test build deps format clean diagrams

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

# doc/architecture.md's diagrams from their sources, doc/pipeline.dot and doc/architecture_table.py (needs
# Graphviz's dot; the build does not).
diagrams:
	dot -Tsvg doc/pipeline.dot -o doc/images/pipeline.svg
	dot -Tpng doc/pipeline.dot -o doc/images/pipeline.png
	python3 doc/architecture_table.py
	dot -Tsvg doc/architecture.dot -o doc/images/architecture.svg
	dot -Tpng doc/architecture.dot -o doc/images/architecture.png

clean:
	rm -rf build
