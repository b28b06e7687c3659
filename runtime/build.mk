# wheelsim: the GSL runtime (C99), generic over the models linked into it.
#
# Provides to the other fragments:
#   $(BUILD)/wheelsim   the simulator, linked with every model in models/
#   WS_LIB_OBJS         the runtime's objects without the CLI, for unit tests
#   WS_MAIN_OBJ         the CLI's objects, main() among them, to link a wheelsim
#                       with other models (they name the model registry)
#   WS_LINE_OBJS        the number printer and line writer alone (line_buf.h)
#   WS_LIBS             the libraries every link of runtime objects needs
#   WS_PROGRAM_LIBS     the same for a wheelsim program (WS_MAIN_OBJ linked in)
#
# The runtime is C99 but for one C++ file, the number printer
# (shortest_double.cc, fmt header-only), which needs libstdc++.

# The runtime's rooms (README, Layout). Objects are named by their source's
# basename, so basenames are unique across rooms.
WS_ROOMS    := model sim plan control io sweep cli
WS_DIRS     := $(addprefix runtime/,$(WS_ROOMS))
WS_CLI_SRCS := $(wildcard runtime/cli/*.c)
WS_SRCS     := $(filter-out $(WS_CLI_SRCS),$(wildcard $(addsuffix /*.c,$(WS_DIRS))))
WS_CXX_SRCS := $(wildcard $(addsuffix /*.cc,$(WS_DIRS)))
WS_LIB_OBJS := $(addprefix $(BUILD)/runtime/,$(notdir $(patsubst %.c,%.o,$(WS_SRCS)) $(patsubst %.cc,%.o,$(WS_CXX_SRCS))))
vpath %.c  $(WS_DIRS)
vpath %.cc $(WS_DIRS)
WS_MAIN_OBJ := $(addprefix $(BUILD)/runtime/,$(notdir $(WS_CLI_SRCS:.c=.o)))
WS_LINE_OBJS := $(BUILD)/runtime/line_buf.o $(BUILD)/runtime/shortest_double.o
# GSL and libstdc++ are linked statically (Debian's -dev packages ship the
# .a): resolving their symbols at every start was a good part of a short
# run. Against the same objects linked with both shared (50 alternating runs,
# median ratio), start-up alone (--list-models) takes 0.69 of the time, the
# whole 6 s free-motion run at rtol = atol = 1e-10 0.84.
WS_LIBS      = -Wl,-Bstatic $(filter-out -lm,$(GSL_LIBS)) -lstdc++ -Wl,-Bdynamic -lm
# A wheelsim program goes further and is linked fully static, C library and
# all, so that no dynamic loader runs at its start: a short run is mostly
# start-up, and an empty static program starts in 0.79 of an empty dynamic
# one's time here. The sanitizers need their shared runtime, so a sanitized
# build keeps WS_LIBS.
ifeq ($(SANITIZE),1)
WS_PROGRAM_LIBS = $(WS_LIBS)
else
WS_PROGRAM_LIBS = -static $(filter-out -lm,$(GSL_LIBS)) -lstdc++ -lm
endif

$(BUILD)/runtime/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(DEPFLAGS) $(GSL_CFLAGS) -c $< -o $@

# No exceptions or RTTI: the printer throws nothing a C caller could catch.
$(BUILD)/runtime/%.o: %.cc
	@mkdir -p $(dir $@)
	$(CXX) -std=c++17 $(WARN) $(CXXFLAGS) $(SAN) -fno-exceptions -fno-rtti $(WS_INCLUDES) $(DEPFLAGS) -c $< -o $@

$(BUILD)/wheelsim: $(WS_MAIN_OBJ) $(WS_LIB_OBJS) $(MODEL_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ $(WS_PROGRAM_LIBS) -o $@
