# Top-level build. Outputs go to build/ (and out/ for `make run`); both are git-ignored.
#
#   make run               install deps, build, simulate the paper's run, plot into out/hilare/
#   make run MODEL=NAME    the same for models/NAME.toml (any model the planner supports), into out/NAME/
#   make test              install deps, build, run every test (the per-model
#                          matrices on a representative subset: tests/model_set.sh)
#   make check             make test, then those matrices on every model and point
#   make test SANITIZE=1   make test under AddressSanitizer + UBSan
#   make generate          regenerate generated/ from models/
#   make check-generated   fail if generated/ differs from what wheelgen emits now
#   make bench             benchmarks against SymPy and Simbody (never part of test)
#   make fuzz              bounded libFuzzer run of the model loader
#   make python            the shared library of `import wheeldyn` (runtime/python/)

BUILD ?= build
OUT   ?= out
CC    ?= gcc
CXX   ?= g++

MODELS      := $(wildcard models/*.toml)
MODEL_NAMES := $(basename $(notdir $(MODELS)))

# Package flags are recursive (=) so they are read when a recipe runs, that is
# after scripts/deps has had its chance to install the packages.
# toml++ is compiled in, header-only: Debian ships no static libtomlplusplus.
GINAC_CFLAGS = $(shell pkg-config --cflags ginac) -DTOML_HEADER_ONLY=1
# GiNaC and CLN are linked statically (Debian's -dev packages ship the .a):
# wheelgen is a short-lived process, and resolving libginac's C++ symbols at
# every start cost 5 to 12 ms of a 30 ms run here.
GINAC_LIBS   = -Wl,-Bstatic -lginac -lcln -Wl,-Bdynamic -lgmp
# wheelgen itself goes further and is fully static, so that no dynamic loader
# runs at its start: relocating libstdc++'s symbols was a third of a 7 ms
# `wheelgen --help`. The sanitizers need their shared runtime.
ifeq ($(SANITIZE),1)
WHEELGEN_LIBS = $(GINAC_LIBS)
else
WHEELGEN_LIBS = -static -lginac -lcln -lgmp
endif
GSL_CFLAGS   = $(shell pkg-config --cflags gsl)
GSL_LIBS     = $(shell pkg-config --libs gsl)
CMOCKA_LIBS  = $(shell pkg-config --libs cmocka)

WARN     := -Wall -Wextra -Werror
CFLAGS   ?= -O2 -g
CXXFLAGS ?= -O2 -g
ifeq ($(SANITIZE),1)
SAN      := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
BUILD    := build/sanitize
# Every sanitized program, in recipes and in tests, reads these.
export LSAN_OPTIONS  := suppressions=$(CURDIR)/tests/lsan.supp print_suppressions=0
export UBSAN_OPTIONS := print_stacktrace=1 halt_on_error=1
# The 50-digit precision test runs ten times slower under the sanitizers
# (about 8 minutes for every point); there it checks memory and UB on every
# path, which a few points exercise.
export WS_PRECISION_POINTS := 20
# A test that kills processes at each system call skips that loop here: a
# SIGKILL leaves the sanitizers nothing to report, and their runtime's own
# calls multiply the kill points a hundredfold.
export WS_SANITIZED := 1
endif
# Each room of gen/ and runtime/ is on the include path: a header is named
# by its basename, and tests/layering.sh checks which rooms may include which.
WS_INCLUDES  = $(addprefix -I,$(WS_DIRS))
# The generator also reads the runtime's model limits (model_limits.h, plain
# C), so that both sides hold one statement of them.
GEN_INCLUDES = $(addprefix -I,$(GEN_DIRS)) -Iruntime/model
ALL_CFLAGS   = -std=c99 $(WARN) -pedantic $(CFLAGS) $(SAN) $(WS_INCLUDES) -Igenerated
ALL_CXXFLAGS = -std=c++17 $(WARN) $(CXXFLAGS) $(SAN) $(GEN_INCLUDES) $(GINAC_CFLAGS)
LDFLAGS_SAN  = $(SAN)
# Every compiled object records the headers it read (-MMD) and survives a
# header's removal (-MP); the .d files are read back below.
DEPFLAGS     = -MMD -MP

.PHONY: all deps run python test test-bins test-suite test-full check bench fuzz fuzz-run generate generated-orphans check-generated clean FORCE
all: $(BUILD)/wheelgen $(BUILD)/wheelsim

# scripts/deps installs only what the target needs: run (build and simulate),
# test (adds the test tools and peers), bench (adds the bench peers).
deps:
	@scripts/deps run

include gen/build.mk
include runtime/build.mk
include runtime/python/build.mk
include tests/build.mk

# Each model's run has a folder of its own, emptied first, so that no figure
# of another model or of an earlier run stays beside this run's.
MODEL ?= hilare
RUN_DIR = $(OUT)/$(MODEL)
ifneq ($(filter run,$(MAKECMDGOALS)),)
ifeq ($(filter $(MODEL),$(MODEL_NAMES)),)
$(error make run: MODEL=$(MODEL): there is no models/$(MODEL).toml)
endif
endif
run: deps
	@$(MAKE) --no-print-directory $(BUILD)/wheelsim
	@rm -rf $(RUN_DIR) && mkdir -p $(RUN_DIR)
	$(BUILD)/wheelsim --model $(MODEL) --out $(RUN_DIR)/$(MODEL).csv --footprint $(RUN_DIR)/$(MODEL).footprint.csv
	scripts/plot --animate $(if $(wildcard models/$(MODEL).captions),--captions models/$(MODEL).captions) \
	    $(RUN_DIR)/$(MODEL).csv $(RUN_DIR)/$(MODEL).footprint.csv $(RUN_DIR)

# The test binaries are built first, on every core (TEST_JOBS, default
# nproc), then the suite runs as many tests at a time.
TEST_JOBS ?= $(shell nproc 2>/dev/null || echo 1)
test:
	@scripts/deps test
	@$(MAKE) --no-print-directory -j$(TEST_JOBS) test-bins
	@$(MAKE) --no-print-directory test-suite

check:
	@$(MAKE) --no-print-directory test
	@$(MAKE) --no-print-directory test-full

fuzz:
	@scripts/deps test
	@$(MAKE) --no-print-directory fuzz-run

bench:
	@scripts/deps bench
	@$(MAKE) --no-print-directory all
	scripts/bench/run

python: deps
	@$(MAKE) --no-print-directory $(PY_LIB)

clean:
	rm -rf build $(OUT)

# A .d file whose source is gone (moved or removed) is skipped: its object's
# rule names the source anew, and make would otherwise stop at the old path.
-include $(shell find $(BUILD) -name '*.d' 2>/dev/null | xargs -r awk 'FNR == 1 { \
    sub(/^[^:]*: */, ""); split($$0, src, " "); \
    if ((getline line < src[1]) >= 0) print FILENAME; close(src[1]); nextfile }')
