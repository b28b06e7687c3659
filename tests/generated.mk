# Numeric and build checks of the generated C:
#   test_generated   the derivation's identities at random states, every model
#   test_lagrange    eq. 2 with multipliers against the reduced eq. 3, and
#                    the generated multipliers against its KKT solve
#   test_firmware_api  forces, loads, inverse dynamics, Jacobians, odometry
#   test_sparsity    each header's Jacobian nonzero patterns, every model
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

$(BUILD)/tests/test_firmware_api: tests/test_firmware_api.c $(BUILD)/tests/model_check.o $(TEST_MODEL_OBJS)
	@mkdir -p $(dir $@)
	$(CC) $(GENTEST_CFLAGS) $^ -o $@ $(LDFLAGS_SAN) $(GENTEST_LIBS)

TEST_BINS += $(BUILD)/tests/test_firmware_api
TESTS     += $(BUILD)/tests/test_firmware_api

# The float build on an emulated Cortex-M4 against the host double build.
TESTS     += tests/target_cortex_m4.sh
FULL_TESTS += tests/target_cortex_m4.sh
# The README's example firmware step compiles.
TESTS     += tests/firmware_example.sh

# The compile script also checks the test models' code, so it needs them.
TEST_BINS += $(BUILD)/tests/test_generated $(BUILD)/tests/test_lagrange $(TEST_MODEL_SRCS)
TESTS     += $(BUILD)/tests/test_generated $(BUILD)/tests/test_lagrange tests/generated_compile.sh
FULL_TESTS += tests/generated_compile.sh

# A C++17 consumer of a generated header, linked against the C object.
$(BUILD)/tests/cxx_hilare.o: generated/hilare.c generated/hilare.h
	@mkdir -p $(dir $@)
	$(CC) -std=c99 $(WARN) -pedantic $(CFLAGS) $(SAN) -c $< -o $@

$(BUILD)/tests/cxx_consumer: tests/cxx_consumer.cpp generated/hilare.h $(BUILD)/tests/cxx_hilare.o
	$(CXX) -std=c++17 $(WARN) -pedantic $(CXXFLAGS) $(SAN) -Igenerated tests/cxx_consumer.cpp $(BUILD)/tests/cxx_hilare.o -o $@ $(LDFLAGS_SAN) -lm

TEST_BINS += $(BUILD)/tests/cxx_consumer
TESTS     += $(BUILD)/tests/cxx_consumer

# The baked variant (generated/<name>_baked.c) against the regular functions
# at the defaults, every model of models/. The test reads the baked headers
# through a list the build writes, rewritten when the model list changes.
BAKED_TEST_OBJS = $(foreach m,$(MODEL_NAMES),$(BUILD)/generated/$(m).o $(BUILD)/generated/$(m)_model.o $(BUILD)/generated/$(m)_baked.o)

$(BUILD)/tests/baked_models.h: $(BUILD)/generated/model_names
	@mkdir -p $(dir $@)
	@{ for m in $(MODEL_NAMES); do echo "#include \"$${m}_baked.h\""; done; \
	   printf '#define BAKED_MODELS(M)'; \
	   for m in $(MODEL_NAMES); do printf ' M(%s, %s)' $$m $$(echo $$m | tr '[:lower:]' '[:upper:]'); done; echo; } >$@

$(BUILD)/tests/test_baked: tests/test_baked.c $(BUILD)/tests/baked_models.h $(BUILD)/tests/model_check.o $(BAKED_TEST_OBJS) \
                           $(foreach m,$(MODEL_NAMES),generated/$(m)_baked.h)
	$(CC) $(GENTEST_CFLAGS) -I$(BUILD)/tests tests/test_baked.c $(BUILD)/tests/model_check.o $(BAKED_TEST_OBJS) -o $@ $(LDFLAGS_SAN) $(GENTEST_LIBS)

TEST_BINS += $(BUILD)/tests/test_baked
TESTS     += $(BUILD)/tests/test_baked

# The Jacobians' nonzero patterns (<NAME>_<FUNCTION>_<OUTPUT>_NZ) of every
# model of models/ and tests/models/, read from their headers through a list
# the build writes, rewritten when the model list changes.
SPARSITY_NAMES = $(MODEL_NAMES) $(TEST_MODEL_NAMES)

$(BUILD)/tests/sparsity_models.h: $(TGEN)/model_names
	@mkdir -p $(dir $@)
	@{ for m in $(SPARSITY_NAMES); do echo "#include \"$${m}.h\""; done; \
	   printf '#define SPARSITY_MODELS(M)'; \
	   for m in $(SPARSITY_NAMES); do printf ' M(%s, %s)' $$m $$(echo $$m | tr '[:lower:]' '[:upper:]'); done; echo; } >$@

$(BUILD)/tests/test_sparsity: tests/test_sparsity.c $(BUILD)/tests/sparsity_models.h $(BUILD)/tests/model_check.o $(TEST_MODEL_OBJS) \
                              $(foreach m,$(MODEL_NAMES),generated/$(m).h) $(foreach m,$(TEST_MODEL_NAMES),$(TGEN)/$(m).h)
	$(CC) $(GENTEST_CFLAGS) -I$(BUILD)/tests -I$(TGEN) tests/test_sparsity.c $(BUILD)/tests/model_check.o $(TEST_MODEL_OBJS) -o $@ $(LDFLAGS_SAN) $(GENTEST_LIBS)

TEST_BINS += $(BUILD)/tests/test_sparsity
TESTS     += $(BUILD)/tests/test_sparsity
