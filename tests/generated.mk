# Numeric and build checks of the generated C:
#   test_generated   the derivation's identities at random states, every model
#   test_lagrange    eq. 2 with multipliers against the reduced eq. 3
#   cxx_consumer     a C++17 program against hilare.h, linked with g++
#   generated_compile.sh   standalone C99 builds (host double/float, Cortex-M4)
#                          and the purity rules of generated/<name>.{c,h}
# The C tests link TEST_MODEL_OBJS, so they cover models/ and tests/models/.

GENTEST_CFLAGS = $(ALL_CFLAGS) $(GSL_CFLAGS) -Itests
GENTEST_LIBS   = $(GSL_LIBS) $(CMOCKA_LIBS) -lm

$(BUILD)/tests/%.o: tests/%.c
	@mkdir -p $(dir $@)
	$(CC) $(GENTEST_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(BUILD)/tests/test_generated: $(BUILD)/tests/test_generated.o $(BUILD)/tests/model_check.o $(TEST_MODEL_OBJS)
	$(CC) $^ -o $@ $(LDFLAGS_SAN) $(GENTEST_LIBS)

$(BUILD)/tests/test_lagrange: $(BUILD)/tests/test_lagrange.o $(BUILD)/tests/model_check.o $(TEST_MODEL_OBJS)
	$(CC) $^ -o $@ $(LDFLAGS_SAN) $(GENTEST_LIBS)

# The compile script also checks the test models' code, so it needs them.
TEST_BINS += $(BUILD)/tests/test_generated $(BUILD)/tests/test_lagrange $(TEST_MODEL_SRCS)
TESTS     += $(BUILD)/tests/test_generated $(BUILD)/tests/test_lagrange tests/generated_compile.sh

# A C++17 consumer of a generated header, linked against the C object.
$(BUILD)/tests/cxx_hilare.o: generated/hilare.c generated/hilare.h
	@mkdir -p $(dir $@)
	$(CC) -std=c99 $(WARN) -pedantic $(CFLAGS) $(SAN) -c $< -o $@

$(BUILD)/tests/cxx_consumer: tests/cxx_consumer.cpp generated/hilare.h $(BUILD)/tests/cxx_hilare.o
	$(CXX) -std=c++17 $(WARN) -pedantic $(CXXFLAGS) $(SAN) -Igenerated tests/cxx_consumer.cpp $(BUILD)/tests/cxx_hilare.o -o $@ $(LDFLAGS_SAN) -lm

TEST_BINS += $(BUILD)/tests/cxx_consumer
TESTS     += $(BUILD)/tests/cxx_consumer
