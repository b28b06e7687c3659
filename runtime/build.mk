# wheelsim: the GSL runtime (C99), generic over the models linked into it.
#
# Provides to the other fragments:
#   $(BUILD)/wheelsim   the simulator, linked with every model in models/
#   WS_LIB_OBJS         the runtime's objects without main(), for unit tests
#   WS_MAIN_OBJ         main() alone, to link a wheelsim with other models

WS_SRCS     := $(filter-out runtime/wheelsim.c,$(wildcard runtime/*.c))
WS_LIB_OBJS := $(patsubst runtime/%.c,$(BUILD)/runtime/%.o,$(WS_SRCS))
WS_MAIN_OBJ := $(BUILD)/runtime/wheelsim.o

$(BUILD)/runtime/%.o: runtime/%.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(DEPFLAGS) $(GSL_CFLAGS) -c $< -o $@

$(BUILD)/wheelsim: $(WS_MAIN_OBJ) $(WS_LIB_OBJS) $(MODEL_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ $(GSL_LIBS) -lm -o $@
