# The Python interface (runtime/python/): tests/python_api.sh runs pytest
# on tests/python/ against libwheeldyn.so, $(PYT)/python_reference (the
# static build's descriptor functions, point by point) and wheelsim.
PYT := $(BUILD)/tests/python

$(PYT)/python_reference.o: tests/python_reference.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(PYT)/python_reference: $(PYT)/python_reference.o $(MODEL_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ -lm -o $@

TEST_BINS  += $(PY_LIB) $(PYT)/python_reference $(BUILD)/wheelsim
TESTS      += tests/python_api.sh
FULL_TESTS += tests/python_api.sh
