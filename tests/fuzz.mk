# make fuzz: a bounded libFuzzer run (clang, -fsanitize=fuzzer,address) of the
# model loader and derivation front end, seeded with every model file we have.
# Not part of TESTS; .ci/run runs it for FUZZ_SECONDS. A crash, leak, OOM or a
# unit over -timeout fails the run; libFuzzer's slow-unit reports (over 10 s)
# are listed but do not fail it. The harness's temporary file goes to a
# TMPDIR of the run's own, which must be empty at the end, even after a unit
# that timed out. -timeout is a hang detector: the slowest
# committed model derives in 25-40 s under this instrumented build (ASan and
# UBSan at -O1, about 13 times the plain build's time, on the 2-core build
# machine), so 90 s leaves room for its mutations and catches a hang.
FUZZ_SECONDS ?= 60
FUZZ_DIR     := build/fuzz
FUZZ_SRCS    := $(filter-out gen/main.cpp,$(GEN_SRCS))

$(FUZZ_DIR)/fuzz_model: tests/fuzz_model.cpp $(FUZZ_SRCS) $(wildcard $(addsuffix /*.h,$(GEN_DIRS)))
	@mkdir -p $(dir $@)
	clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined $(GEN_INCLUDES) \
	    $(GINAC_CFLAGS) tests/fuzz_model.cpp $(FUZZ_SRCS) -o $@ $(GINAC_LIBS)

fuzz-run: $(FUZZ_DIR)/fuzz_model
	@rm -rf $(FUZZ_DIR)/corpus $(FUZZ_DIR)/crashes && mkdir -p $(FUZZ_DIR)/corpus $(FUZZ_DIR)/crashes
	@cp models/*.toml tests/models/*.toml tests/bad_models/*.toml $(FUZZ_DIR)/corpus/
	@rm -rf $(FUZZ_DIR)/tmp && mkdir -p $(FUZZ_DIR)/tmp
	@TMPDIR=$(CURDIR)/$(FUZZ_DIR)/tmp LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp $(FUZZ_DIR)/fuzz_model \
	    -max_total_time=$(FUZZ_SECONDS) -max_len=8192 -timeout=90 -rss_limit_mb=4096 \
	    -artifact_prefix=$(FUZZ_DIR)/crashes/ -print_final_stats=1 $(FUZZ_DIR)/corpus >$(FUZZ_DIR)/log 2>&1; \
	    status=$$?; grep -E 'ERROR|SUMMARY|Test unit|stat::(number_of_executed_units|new_units_added|peak_rss)' $(FUZZ_DIR)/log; \
	    slow=$$(ls $(FUZZ_DIR)/crashes | grep -c '^slow-unit-'); \
	    left=$$(ls -A $(FUZZ_DIR)/tmp); \
	    [ -z "$$left" ] || { echo "fuzz: FAILED: the harness left $$left"; status=1; }; \
	    [ "$$slow" -eq 0 ] || echo "fuzz: $$slow unit(s) slower than 10 s (kept in $(FUZZ_DIR)/crashes; not failures below -timeout)"; \
	    if [ $$status -ne 0 ] || [ -n "$$(ls $(FUZZ_DIR)/crashes | grep -v '^slow-unit-')" ]; then \
	        echo "fuzz: FAILED (exit $$status; see $(FUZZ_DIR)/log and $(FUZZ_DIR)/crashes)"; exit 1; fi; \
	    echo "fuzz: no crash in $(FUZZ_SECONDS) s"
