# The generator's own tests (issue 2): symbolic properties of the derivation,
# bad model files, byte-stable regeneration, all-or-nothing writes.
$(BUILD)/tests/test_symbolic: tests/test_symbolic.cpp $(GEN_LIB_OBJS)
	@mkdir -p $(dir $@)
	$(CXX) $(ALL_CXXFLAGS) $^ -o $@ $(LDFLAGS_SAN) $(GINAC_LIBS) $(CMOCKA_LIBS)

TEST_BINS += $(BUILD)/tests/test_symbolic $(BUILD)/wheelgen
TESTS     += $(BUILD)/tests/test_symbolic
TESTS     += tests/bad_models.sh tests/regeneration.sh
