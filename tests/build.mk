# Test suite. Each tests/<area>.mk appends to:
#   TEST_BINS   files that must be built before the suite runs
#   TESTS       executables (test binaries or scripts, no arguments); a test passes when it exits 0
#   FULL_TESTS  those of TESTS that repeat one check over every model or point
#               and run a subset of them in `make test`; `make check` runs
#               them again with WS_FULL=1, over the full set
# tests/run runs them TEST_JOBS at a time (default: nproc) and ends with
# "tests: N passed, N failed".
TEST_BINS  :=
TESTS      :=
FULL_TESTS :=

include $(sort $(filter-out tests/build.mk,$(wildcard tests/*.mk)))

# The slowest tests start first, so that none of them starts late and runs
# on alone while the other cores idle: a fixed order, by the CPU times
# tests/run prints (make test, 2 cores), not one recorded at run time, since
# CI starts from a clean tree where no recorded times would exist.
SLOW_TESTS := tests/generated_compile.sh tests/target_cortex_m4.sh tests/wheelgen_only.sh \
              tests/atomic_writes.sh tests/hostile_text.sh tests/reserved_names.sh \
              tests/build_follows_models.sh tests/bench_smoke.sh tests/wheelsim_plot.sh tests/make_run.sh \
              tests/regeneration.sh $(BUILD)/tests/test_precision tests/wheelsim_models.sh \
              tests/wheelsim_posture.sh tests/wheelsim_footprint.sh tests/peer_simbody.sh \
              tests/wheelsim_columns.sh tests/wheelsim_dense.sh tests/bad_models.sh \
              tests/sweep_engines.sh
ordered = $(filter $(1),$(SLOW_TESTS)) $(filter-out $(SLOW_TESTS),$(1))

# make test's precision test checks the first 20 points of each model (as
# the sanitized suite does), make check every point; the sanitized suite
# keeps its cap.
test-bins: $(TEST_BINS)

test-suite: $(TEST_BINS)
	@BUILD=$(BUILD) WS_PRECISION_POINTS=$${WS_PRECISION_POINTS:-20} tests/run $(call ordered,$(TESTS))

test-full: $(TEST_BINS)
	@BUILD=$(BUILD) WS_FULL=1 $(if $(filter 1,$(SANITIZE)),,WS_PRECISION_POINTS=) tests/run $(call ordered,$(FULL_TESTS))
