# wheelgen: the symbolic generator (C++17, GiNaC), and the generated model code.
#
# Provides to the other fragments:
#   $(BUILD)/wheelgen   the generator
#   MODEL_OBJS          objects of every models/*.toml: generated code, glue and
#                       a registry (ws_models[]) of them; what wheelsim links
#   TEST_MODEL_OBJS     the same for models/ plus tests/models/*.toml (generated
#                       into $(BUILD)/test-generated, never committed)
#   GEN_LIB_OBJS        the generator's objects without main(), for its tests

GEN_SRCS     := $(wildcard gen/*.cpp)
GEN_LIB_OBJS := $(patsubst gen/%.cpp,$(BUILD)/gen/%.o,$(filter-out gen/main.cpp,$(GEN_SRCS)))

$(BUILD)/gen/%.o: gen/%.cpp $(wildcard gen/*.h)
	@mkdir -p $(dir $@)
	$(CXX) $(ALL_CXXFLAGS) -c $< -o $@

$(BUILD)/wheelgen: $(BUILD)/gen/main.o $(GEN_LIB_OBJS)
	$(CXX) $(LDFLAGS_SAN) $^ $(GINAC_LIBS) -o $@

# Regenerate the committed files. wheelgen writes all of them or none.
generate: $(BUILD)/wheelgen
	$(BUILD)/wheelgen -o generated $(MODELS)

# GENERATED_DIR lets the test of this target point it at a tampered copy.
GENERATED_DIR ?= generated
check-generated: $(BUILD)/wheelgen
	@rm -rf $(BUILD)/check-generated && mkdir -p $(BUILD)/check-generated
	@$(BUILD)/wheelgen -o $(BUILD)/check-generated $(MODELS) >/dev/null
	@if diff -r $(GENERATED_DIR) $(BUILD)/check-generated >$(BUILD)/check-generated.diff; then \
	    echo "check-generated: $(GENERATED_DIR)/ is up to date"; \
	else \
	    head -n 40 $(BUILD)/check-generated.diff; \
	    echo "check-generated: $(GENERATED_DIR)/ is stale: run 'make generate' and commit it"; exit 1; \
	fi

# --- generated model code, compiled for the host runtime -------------------
GEN_C_FLAGS = -std=c99 $(WARN) -pedantic $(CFLAGS) $(SAN) -Iruntime

MODEL_OBJS := $(foreach m,$(MODEL_NAMES),$(BUILD)/generated/$(m).o $(BUILD)/generated/$(m)_model.o) \
              $(BUILD)/generated/model_registry.o

$(BUILD)/generated/%.o: generated/%.c generated/*.h runtime/wheel_model.h
	@mkdir -p $(dir $@)
	$(CC) $(GEN_C_FLAGS) -Igenerated -c $< -o $@

$(BUILD)/generated/model_registry.c: scripts/model-registry $(MODELS)
	@mkdir -p $(dir $@)
	scripts/model-registry $(MODEL_NAMES) >$@

$(BUILD)/generated/model_registry.o: $(BUILD)/generated/model_registry.c runtime/wheel_model.h
	$(CC) $(GEN_C_FLAGS) -c $< -o $@

TEST_MODELS      := $(wildcard tests/models/*.toml)
TEST_MODEL_NAMES := $(basename $(notdir $(TEST_MODELS)))
TGEN             := $(BUILD)/test-generated
TEST_MODEL_OBJS  := $(foreach m,$(MODEL_NAMES),$(BUILD)/generated/$(m).o $(BUILD)/generated/$(m)_model.o) \
                    $(foreach m,$(TEST_MODEL_NAMES),$(TGEN)/$(m).o $(TGEN)/$(m)_model.o) \
                    $(TGEN)/model_registry.o

$(TGEN)/stamp: $(BUILD)/wheelgen $(TEST_MODELS)
	@mkdir -p $(TGEN)
	$(BUILD)/wheelgen -o $(TGEN) $(TEST_MODELS) >/dev/null
	@touch $@

$(TGEN)/%.c $(TGEN)/%.h: $(TGEN)/stamp ;

$(TGEN)/%.o: $(TGEN)/%.c $(TGEN)/stamp runtime/wheel_model.h
	$(CC) $(GEN_C_FLAGS) -I$(TGEN) -c $< -o $@

$(TGEN)/model_registry.c: scripts/model-registry $(MODELS) $(TEST_MODELS)
	@mkdir -p $(dir $@)
	scripts/model-registry $(MODEL_NAMES) $(TEST_MODEL_NAMES) >$@

$(TGEN)/model_registry.o: $(TGEN)/model_registry.c runtime/wheel_model.h
	$(CC) $(GEN_C_FLAGS) -c $< -o $@
