# libwheeldyn.so: the Python interface's shared library (runtime/python/).
#
# Provides to the other fragments:
#   $(BUILD)/libwheeldyn.so   every model of models/ (generated code, glue and
#                             registry), the runtime with wheelsim's run steps
#                             but not its main(), and runtime/python/*.c
#   PY_LIB                    that path
#
# Its objects are compiled with -fPIC into $(BUILD)/pic/, so that the static
# wheelsim and its objects stay as they are. They are never sanitized: a
# sanitized library cannot be loaded into an unsanitized Python.

PY_DIR      := runtime/python
PY_SRCS     := $(wildcard $(PY_DIR)/*.c)
PIC         := $(BUILD)/pic
PY_LIB      := $(BUILD)/libwheeldyn.so
PIC_CFLAGS   = -std=c99 $(WARN) -pedantic $(CFLAGS) -fPIC $(WS_INCLUDES) -I$(PY_DIR) -Igenerated
PIC_OBJS    := $(addprefix $(PIC)/runtime/,$(notdir $(patsubst %.c,%.o,$(WS_SRCS) $(PY_SRCS)) \
                   $(patsubst %.cc,%.o,$(WS_CXX_SRCS)) \
                   $(patsubst %.c,%.o,$(filter-out runtime/cli/wheelsim.c,$(WS_CLI_SRCS))))) \
               $(foreach m,$(MODEL_NAMES),$(PIC)/generated/$(m).o $(PIC)/generated/$(m)_model.o) \
               $(PIC)/generated/model_registry.o
vpath %.c $(PY_DIR)

$(PIC)/runtime/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(PIC_CFLAGS) $(DEPFLAGS) $(GSL_CFLAGS) -c $< -o $@

$(PIC)/runtime/%.o: %.cc
	@mkdir -p $(dir $@)
	$(CXX) -std=c++17 $(WARN) $(CXXFLAGS) -fPIC -fno-exceptions -fno-rtti $(WS_INCLUDES) $(DEPFLAGS) -c $< -o $@

$(PIC)/generated/%.o: generated/%.c
	@mkdir -p $(dir $@)
	$(CC) -std=c99 $(WARN) -pedantic $(CFLAGS) -fPIC -Iruntime/model -Igenerated $(DEPFLAGS) -c $< -o $@

$(PIC)/generated/model_registry.o: $(BUILD)/generated/model_registry.c | $(MODELS_SETTLED)
	@mkdir -p $(dir $@)
	$(CC) -std=c99 $(WARN) -pedantic $(CFLAGS) -fPIC -Iruntime/model $(DEPFLAGS) -c $< -o $@

# GSL and libstdc++ shared: Debian's static archives are not position-independent.
$(PY_LIB): $(PIC_OBJS)
	$(CC) -shared $^ $(GSL_LIBS) -lstdc++ -lm -o $@
