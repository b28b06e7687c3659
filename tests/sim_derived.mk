# Derived parameters and steering limits: the generated derive function on
# every model of the registry (models/ and tests/models/), and wheelsim's
# --param, --describe and limited plans in the scripts.
$(SIMT)/test_derived: $(SIMT)/test_derived.o $(TEST_MODEL_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ $(SIM_TEST_LIBS) -o $@

TEST_BINS += $(SIMT)/test_derived
TESTS     += $(SIMT)/test_derived tests/wheelsim_derived.sh tests/wheelsim_limits.sh
