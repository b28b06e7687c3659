# Benchmarks: `make bench` runs scripts/bench/run, never part of the
# suite; tests/bench_smoke.sh (one repetition, tiny sizes) is.
#
# BENCH_BINS are the binaries scripts/bench/run needs beyond what it compiles
# itself (the rhs harness, against generated code it writes at run time).

BENCH_BINS := $(BUILD)/wheelgen $(BUILD)/tests/sim/wheelsim_all $(BUILD)/peer/simbody_hilare $(BUILD)/bench/sim_bench \
              $(BUILD)/bench/batch_bench $(PY_LIB)

# wheelsim's integration loop, timed in-process (scripts/bench/sim_bench.c).
# It links the test models too: the benchmarks run the frozen paper model.
$(BUILD)/bench/sim_bench: scripts/bench/sim_bench.c $(WS_LIB_OBJS) $(TEST_MODEL_OBJS)
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(GSL_CFLAGS) $< $(WS_LIB_OBJS) $(TEST_MODEL_OBJS) $(LDFLAGS_SAN) $(WS_LIBS) -o $@

# The rhs loop of benchmark 6 over models/, as libwheeldyn.so holds them.
$(BUILD)/bench/batch_bench: scripts/bench/batch_bench.c $(MODEL_OBJS)
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $< $(MODEL_OBJS) $(LDFLAGS_SAN) -lm -o $@

TEST_BINS += $(BENCH_BINS)
TESTS     += tests/bench_smoke.sh
