# Set-up and entry points for a fresh Debian 12 machine (see README.md).
#   make build  - install missing apt packages, build the catkin workspace in .ws/
#   make test   - build, then every gtest and rostest; fails when any fails or none ran; then
#                 catkin_lint and the install-space check (scripts/check_install)
#   make bench  - build, run the benchmarks, rewrite bench/RESULTS.md with the figures
#   make demo   - build, run the simulated pivot demo headless and print its outcome
REPO := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
WS   := $(REPO)/.ws
# The pyenv python3 on PATH cannot see ROS's Python modules: /usr/bin must come first everywhere.
export PATH := /usr/bin:/bin:/usr/sbin:/sbin:$(PATH)
export ROS_MASTER_URI ?= http://127.0.0.1:11311
export ROS_IP ?= 127.0.0.1
JOBS ?= 2
CATKIN := cd $(WS) && catkin_make -j$(JOBS) -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release

.PHONY: deps workspace build test bench demo clean

deps:
	@$(REPO)/scripts/install_deps

# The repository is a catkin stack (PACKAGES). The workspace lives in the git-ignored .ws/; its src/
# links to each package folder, never to the repository itself (which holds .ws: a link to it would
# be a loop that rosrun and find walk into). The python dist-packages folder must exist before the
# first configure, or catkin caches PYTHONPATH=''.
PACKAGES := baxter_core_msgs baxter_pivoting
workspace: deps
	@mkdir -p $(WS)/src $(WS)/devel/lib/python3/dist-packages
	@for p in $(PACKAGES); do ln -sfn $(REPO)/$$p $(WS)/src/$$p; done

build: workspace
	$(CATKIN)

test: build
	@$(REPO)/scripts/run_tests $(WS) $(JOBS)
	@$(REPO)/scripts/check_install $(WS)

bench: build
	@$(REPO)/scripts/run_bench $(WS)

demo: build
	@$(REPO)/scripts/run_demo $(WS)

clean:
	rm -rf $(WS)
