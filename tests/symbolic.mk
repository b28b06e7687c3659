# The generator's own tests: symbolic properties of the derivation, bad
# model files, byte-stable regeneration, all-or-nothing writes.
$(BUILD)/tests/%.o: tests/%.cpp
	@mkdir -p $(dir $@)
	$(CXX) $(ALL_CXXFLAGS) $(DEPFLAGS) -c $< -o $@

$(BUILD)/tests/test_symbolic: $(BUILD)/tests/test_symbolic.o $(GEN_LIB_OBJS)
	$(CXX) $^ -o $@ $(LDFLAGS_SAN) $(GINAC_LIBS) $(CMOCKA_LIBS)

TEST_BINS += $(BUILD)/tests/test_symbolic $(BUILD)/wheelgen
TESTS     += $(BUILD)/tests/test_symbolic
TESTS     += tests/bad_models.sh tests/regeneration.sh tests/build_follows_models.sh tests/wheelgen_only.sh
FULL_TESTS += tests/wheelgen_only.sh
# The files of a run replace their targets as one set, even when killed.
TESTS     += tests/atomic_writes.sh
TESTS     += tests/reserved_names.sh
# Text from a model file never becomes code.
TESTS     += tests/hostile_text.sh
# Gearmotors and friction: closed forms and the energy balance of a test model.
TESTS     += tests/drivetrain.sh
# An allocation failure names the model file; CLN and GMP throw, not abort.
TESTS     += tests/out_of_memory.sh
$(BUILD)/tests/test_allocators: $(BUILD)/tests/test_allocators.o $(BUILD)/gen/out_of_memory.o
	$(CXX) $^ -o $@ $(LDFLAGS_SAN) $(GINAC_LIBS) $(CMOCKA_LIBS)
TEST_BINS += $(BUILD)/tests/test_allocators
TESTS     += $(BUILD)/tests/test_allocators

# 50-digit reference: a probe per model and precision, and the C++
# test that evaluates the derivation in CLN and compares.
PROBES := $(foreach m,$(MODEL_NAMES),$(BUILD)/tests/probe_$(m)_double $(BUILD)/tests/probe_$(m)_float)

$(BUILD)/tests/probe_%_double: tests/precision_probe.c generated/%.c generated/%.h
	@mkdir -p $(dir $@)
	$(CC) -std=c99 $(WARN) -pedantic $(CFLAGS) $(SAN) -Igenerated -DMODEL=$* -DMODEL_UPPER=$(shell echo $* | tr a-z A-Z) \
	    -DMODEL_HEADER='"$*.h"' tests/precision_probe.c generated/$*.c -o $@ $(LDFLAGS_SAN) -lm

$(BUILD)/tests/probe_%_float: tests/precision_probe.c generated/%.c generated/%.h
	@mkdir -p $(dir $@)
	$(CC) -std=c99 $(WARN) -pedantic $(CFLAGS) $(SAN) -Igenerated -DMODEL=$* -DMODEL_UPPER=$(shell echo $* | tr a-z A-Z) \
	    -D$(shell echo $* | tr a-z A-Z)_REAL_FLOAT -DMODEL_HEADER='"$*.h"' tests/precision_probe.c generated/$*.c -o $@ $(LDFLAGS_SAN) -lm

$(BUILD)/tests/test_precision: $(BUILD)/tests/test_precision.o $(GEN_LIB_OBJS)
	$(CXX) $^ -o $@ $(LDFLAGS_SAN) $(GINAC_LIBS) $(CMOCKA_LIBS)

TEST_BINS += $(BUILD)/tests/test_precision $(PROBES)
TESTS     += $(BUILD)/tests/test_precision
FULL_TESTS += $(BUILD)/tests/test_precision

# Any order of the wheel blocks gives the same dynamics at the same cost, and
# any form of an expression the same dynamics.
$(BUILD)/tests/test_same_dynamics: $(BUILD)/tests/test_same_dynamics.o $(GEN_LIB_OBJS)
	$(CXX) $^ -o $@ $(LDFLAGS_SAN) $(GINAC_LIBS)

TEST_BINS += $(BUILD)/tests/test_same_dynamics
TESTS     += tests/wheel_order.sh tests/expression_forms.sh
FULL_TESTS += tests/wheel_order.sh
