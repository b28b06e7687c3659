# wheelgen: the symbolic generator (C++17, GiNaC), and the generated model code.
#
# Provides to the other fragments:
#   $(BUILD)/wheelgen   the generator
#   MODEL_OBJS          objects of every models/*.toml: generated code, glue and
#                       a registry (ws_models[]) of them; what wheelsim links
#   TEST_MODEL_OBJS     the same for models/ plus tests/models/*.toml (generated
#                       into $(BUILD)/test-generated, never committed)
#   TEST_MODEL_SRCS     the generated sources of tests/models/*.toml
#   GEN_LIB_OBJS        the generator's objects without main(), for its tests
#   MODELS_SETTLED      order-only prerequisites of any object registering the
#                       models: generated/ complete and of this generator
#
# generated/<name>.* follow what they were made from, not file times: each
# records its model file's SHA-256 on its first line, and
# generated/generator.sha256 records wheelgen's sources (scripts/generator-hash).
# A model is regenerated when its record differs from its file now, every
# model when the generator's does; so a fresh clone regenerates nothing, a
# touched model nothing, an edited or added model only itself. Only the models
# present are compiled and registered, and every build that compiles them
# first deletes the generated files of removed models, as `make generate` does.

# The generator's rooms, in pipeline order (README, Layout). Objects are
# named by their source's basename, so basenames are unique across rooms.
GEN_ROOMS    := model derive api print emit
GEN_DIRS     := gen $(addprefix gen/,$(GEN_ROOMS))
GEN_SRCS     := $(wildcard $(addsuffix /*.cpp,$(GEN_DIRS)))
GEN_LIB_OBJS := $(addprefix $(BUILD)/gen/,$(notdir $(patsubst %.cpp,%.o,$(filter-out gen/main.cpp,$(GEN_SRCS)))))
vpath %.cpp $(GEN_DIRS)

$(BUILD)/gen/%.o: %.cpp
	@mkdir -p $(dir $@)
	$(CXX) $(ALL_CXXFLAGS) $(DEPFLAGS) -c $< -o $@

$(BUILD)/wheelgen: $(BUILD)/gen/main.o $(GEN_LIB_OBJS)
	$(CXX) $(LDFLAGS_SAN) $^ $(WHEELGEN_LIBS) -o $@

# The four files wheelgen writes per model, for a directory and model names,
# and the two more of --bake, which generated/ holds for every model.
MODEL_FILE_PATTERNS := %.h %.c %_model.c %.md
BAKED_FILE_PATTERNS := %_baked.h %_baked.c
model_files = $(foreach m,$(2),$(addprefix $(1)/,$(subst %,$(m),$(MODEL_FILE_PATTERNS))))
baked_files = $(foreach m,$(2),$(addprefix $(1)/,$(subst %,$(m),$(BAKED_FILE_PATTERNS))))
GENERATOR_RECORD := generated/generator.sha256
GENERATED_FILES  := $(call model_files,generated,$(MODEL_NAMES)) $(call baked_files,generated,$(MODEL_NAMES)) \
                    $(GENERATOR_RECORD)

# What is stale, read once as make starts (tens of milliseconds).
GENERATOR_HASH := $(strip $(shell scripts/generator-hash))
ifeq ($(GENERATOR_HASH),$(strip $(file <$(GENERATOR_RECORD))))
STALE_MODELS := $(shell scripts/stale-models generated '$(MODEL_FILE_PATTERNS) $(BAKED_FILE_PATTERNS)' $(MODELS))
else
STALE_MODELS := $(MODEL_NAMES)
# Recorded once every model is made by this generator.
$(GENERATOR_RECORD): $(filter-out $(GENERATOR_RECORD),$(GENERATED_FILES)) FORCE
	echo '$(GENERATOR_HASH)' >$@
endif
$(call model_files,generated,$(STALE_MODELS)) $(call baked_files,generated,$(STALE_MODELS)): FORCE

# One model at a time (a pattern rule's targets are made together), when
# STALE_MODELS names it: the prerequisites are order-only, since times say
# nothing here. wheelgen refuses a file whose `name` is not its basename,
# the stem of these targets.
$(addprefix generated/,$(MODEL_FILE_PATTERNS) $(BAKED_FILE_PATTERNS)): | models/%.toml $(BUILD)/wheelgen
	$(BUILD)/wheelgen --bake -o generated models/$*.toml >/dev/null

# generated/ holds wheelgen's files of the models present and nothing else.
remove_orphans = for f in generated/*; do \
    case " $(GENERATED_FILES) " in *" $$f "*) ;; *) echo "$(1): removing $$f (no models/ file)"; rm -f "$$f" ;; esac; \
done
generated-orphans:
	@$(call remove_orphans,make)

# Regenerate every committed file and delete those of removed models.
generate: $(BUILD)/wheelgen
	$(BUILD)/wheelgen --bake -o generated $(MODELS)
	@echo '$(GENERATOR_HASH)' >$(GENERATOR_RECORD)
	@$(call remove_orphans,generate)

# The committed copy is what firmware users compile without GiNaC, and what
# `make` would otherwise quietly regenerate: compare wheelgen's output with
# generated/ as committed (HEAD), or as on disk outside a git work tree.
# GENERATED_DIR lets a test point it at a given copy instead.
GENERATED_DIR ?=
check-generated: $(BUILD)/wheelgen
	@rm -rf $(BUILD)/check-generated $(BUILD)/committed && mkdir -p $(BUILD)/check-generated $(BUILD)/committed
	@$(BUILD)/wheelgen --bake -o $(BUILD)/check-generated $(MODELS) >/dev/null
	@echo '$(GENERATOR_HASH)' >$(BUILD)/check-generated/$(notdir $(GENERATOR_RECORD))
	@if [ -n "$(GENERATED_DIR)" ]; then ref="$(GENERATED_DIR)"; \
	elif git rev-parse --is-inside-work-tree >/dev/null 2>&1; then \
	    git archive HEAD generated | tar -x -C $(BUILD)/committed && ref=$(BUILD)/committed/generated; \
	else ref=generated; fi; \
	if diff -r "$$ref" $(BUILD)/check-generated >$(BUILD)/check-generated.diff; then \
	    echo "check-generated: the committed generated/ is up to date"; \
	else \
	    head -n 40 $(BUILD)/check-generated.diff; \
	    echo "check-generated: the committed generated/ is stale: run 'make generate' and commit it"; exit 1; \
	fi

# --- generated model code, compiled for the host runtime -------------------
GEN_C_FLAGS = -std=c99 $(WARN) -pedantic $(CFLAGS) $(SAN) -Iruntime/model

MODEL_OBJS := $(foreach m,$(MODEL_NAMES),$(BUILD)/generated/$(m).o $(BUILD)/generated/$(m)_model.o) \
              $(BUILD)/generated/model_registry.o

$(BUILD)/generated/%.o: generated/%.c
	@mkdir -p $(dir $@)
	$(CC) $(GEN_C_FLAGS) $(DEPFLAGS) -Igenerated -c $< -o $@

# A file holding the list of model names, rewritten only when the list
# changes: the registry depends on it, so adding or removing a model file
# (which changes no other file's time) still rebuilds the registry.
# name_list FILE NAMES
name_list = mkdir -p $(dir $(1)) && echo '$(2)' | cmp -s - $(1) 2>/dev/null || echo '$(2)' >$(1)

$(BUILD)/generated/model_names: FORCE
	@$(call name_list,$@,$(MODEL_NAMES))

$(BUILD)/generated/model_registry.c: scripts/model-registry $(BUILD)/generated/model_names
	scripts/model-registry $(MODEL_NAMES) >$@

# Order-only prerequisites of every registry object, so that every build
# that compiles the models records the generator once it has regenerated
# them all, and drops the files of removed models.
MODELS_SETTLED := $(GENERATOR_RECORD) generated-orphans
$(BUILD)/generated/model_registry.o: $(BUILD)/generated/model_registry.c | $(MODELS_SETTLED)
	$(CC) $(GEN_C_FLAGS) $(DEPFLAGS) -c $< -o $@

# --- test models: tests/models/*.toml, generated into the build folder ------
TEST_MODELS      := $(wildcard tests/models/*.toml)
TEST_MODEL_NAMES := $(basename $(notdir $(TEST_MODELS)))
TGEN             := $(BUILD)/test-generated
TEST_MODEL_SRCS  := $(call model_files,$(TGEN),$(TEST_MODEL_NAMES))
TEST_MODEL_OBJS  := $(foreach m,$(MODEL_NAMES),$(BUILD)/generated/$(m).o $(BUILD)/generated/$(m)_model.o) \
                    $(foreach m,$(TEST_MODEL_NAMES),$(TGEN)/$(m).o $(TGEN)/$(m)_model.o) \
                    $(TGEN)/model_registry.o

$(TGEN)/%.h $(TGEN)/%.c $(TGEN)/%_model.c $(TGEN)/%.md: tests/models/%.toml $(BUILD)/wheelgen
	@mkdir -p $(TGEN)
	$(BUILD)/wheelgen -o $(TGEN) $< >/dev/null

$(TGEN)/%.o: $(TGEN)/%.c
	$(CC) $(GEN_C_FLAGS) $(DEPFLAGS) -I$(TGEN) -c $< -o $@

$(TGEN)/model_names: FORCE
	@$(call name_list,$@,$(MODEL_NAMES) $(TEST_MODEL_NAMES))

$(TGEN)/model_registry.c: scripts/model-registry $(TGEN)/model_names
	scripts/model-registry $(MODEL_NAMES) $(TEST_MODEL_NAMES) >$@

$(TGEN)/model_registry.o: $(TGEN)/model_registry.c | $(MODELS_SETTLED)
	$(CC) $(GEN_C_FLAGS) $(DEPFLAGS) -c $< -o $@

# The generated sources are real outputs of wheelgen, not intermediates to
# delete after the build: generated_compile.sh checks the test models' too.
.PRECIOUS: generated/%.h generated/%.c generated/%_model.c generated/%.md generated/%_baked.h generated/%_baked.c \
           $(TGEN)/%.h $(TGEN)/%.c $(TGEN)/%_model.c $(TGEN)/%.md
