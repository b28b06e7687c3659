# Test suite. Each tests/<area>.mk appends to:
#   TEST_BINS  files that must be built before the suite runs
#   TESTS      executables (test binaries or scripts, no arguments); a test passes when it exits 0
# tests/run runs them in order and ends with "tests: N passed, N failed".
TEST_BINS :=
TESTS     :=

include $(sort $(filter-out tests/build.mk,$(wildcard tests/*.mk)))

test-suite: $(TEST_BINS)
	@BUILD=$(BUILD) tests/run $(TESTS)
