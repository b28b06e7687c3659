# wheelsim tests, with the valgrind check and fault injection.
#
# Unit tests (cmocka) of the planner, the controller, the dense-output
# interpolant and the integration loop run on tests/unicycle_model.c, a hand-written model with closed-form
# dynamics. $(SIMT)/wheelsim_unicycle is wheelsim's own main() linked with
# that model only: its fail_x parameter forces an integration failure.
# The tests/wheelsim_*.sh scripts drive the real $(BUILD)/wheelsim, and
# $(SIMT)/wheelsim_all, the same main() linked with tests/models/ as well
# (the frozen paper model among them).

SIMT := $(BUILD)/tests/sim
SIM_TEST_LIBS = $(CMOCKA_LIBS) $(WS_LIBS)

$(SIMT)/%.o: tests/%.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(DEPFLAGS) $(GSL_CFLAGS) -c $< -o $@

$(SIMT)/test_plan: $(SIMT)/test_plan.o $(BUILD)/runtime/plan.o $(BUILD)/runtime/plan_path.o $(BUILD)/runtime/steer.o
	$(CC) $(LDFLAGS_SAN) $^ $(SIM_TEST_LIBS) -o $@

# The whole runtime library: the refusals of ws_select are tested too.
$(SIMT)/test_control: $(SIMT)/test_control.o $(SIMT)/unicycle_model.o $(WS_LIB_OBJS) $(TEST_MODEL_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ $(SIM_TEST_LIBS) -o $@

$(SIMT)/test_footprint: $(SIMT)/test_footprint.o $(SIMT)/unicycle_model.o $(BUILD)/runtime/footprint.o $(WS_LINE_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ $(SIM_TEST_LIBS) -o $@

$(SIMT)/test_sim: $(SIMT)/test_sim.o $(SIMT)/unicycle_model.o $(WS_LIB_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ $(SIM_TEST_LIBS) -o $@

$(SIMT)/test_dense: $(SIMT)/test_dense.o $(BUILD)/runtime/dense.o
	$(CC) $(LDFLAGS_SAN) $^ $(SIM_TEST_LIBS) -o $@

$(SIMT)/unicycle_registry.c: scripts/model-registry
	@mkdir -p $(dir $@)
	scripts/model-registry unicycle >$@

$(SIMT)/unicycle_registry.o: $(SIMT)/unicycle_registry.c
	$(CC) $(ALL_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(SIMT)/wheelsim_unicycle: $(WS_MAIN_OBJ) $(WS_LIB_OBJS) $(SIMT)/unicycle_model.o $(SIMT)/unicycle_registry.o
	$(CC) $(LDFLAGS_SAN) $^ $(WS_PROGRAM_LIBS) -o $@

# Its objects all live elsewhere, so nothing else creates $(SIMT) first.
$(SIMT)/wheelsim_all: $(WS_MAIN_OBJ) $(WS_LIB_OBJS) $(TEST_MODEL_OBJS)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS_SAN) $^ $(WS_PROGRAM_LIBS) -o $@

# wheelsim's own objects with the C library shared, for valgrind's memcheck:
# in a static binary it cannot replace the allocator, sees no allocation and
# flags the C library's own exit code.
$(SIMT)/wheelsim_memcheck: $(WS_MAIN_OBJ) $(WS_LIB_OBJS) $(MODEL_OBJS)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS_SAN) $^ $(WS_LIBS) -o $@

TEST_BINS += $(BUILD)/wheelsim $(SIMT)/wheelsim_all $(SIMT)/wheelsim_memcheck $(SIMT)/test_plan $(SIMT)/test_control $(SIMT)/test_sim $(SIMT)/test_dense \
             $(SIMT)/test_footprint \
             $(SIMT)/wheelsim_unicycle
TESTS     += $(SIMT)/test_plan $(SIMT)/test_control $(SIMT)/test_sim $(SIMT)/test_dense $(SIMT)/test_footprint \
             tests/wheelsim_paper.sh tests/wheelsim_mismatch.sh tests/wheelsim_sampled.sh \
             tests/wheelsim_free_motion.sh tests/wheelsim_work.sh tests/wheelsim_models.sh \
             tests/wheelsim_bad_input.sh tests/wheelsim_inputs.sh tests/wheelsim_failure.sh tests/wheelsim_faults.sh \
             tests/wheelsim_plot.sh tests/wheelsim_valgrind.sh tests/wheelsim_slip.sh \
             tests/wheelsim_offaxle.sh tests/wheelsim_replay.sh tests/wheelsim_footprint.sh \
             tests/wheelsim_residual.sh tests/wheelsim_implicit.sh tests/wheelsim_linearize.sh \
             tests/wheelsim_columns.sh tests/wheelsim_steered.sh tests/wheelsim_dense.sh \
             tests/wheelsim_npy.sh tests/wheelsim_outputs.sh tests/wheelsim_messages.sh tests/make_run.sh

# The closed-loop Jacobian of the implicit steppers, on every model with
# rhs_jacobian (models/ and tests/models/).
$(SIMT)/test_sim_jacobian: $(SIMT)/test_sim_jacobian.o $(BUILD)/tests/model_check.o $(WS_LIB_OBJS) $(TEST_MODEL_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ $(SIM_TEST_LIBS) -o $@

$(SIMT)/test_sim_jacobian.o: tests/test_sim_jacobian.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(DEPFLAGS) $(GSL_CFLAGS) -Itests -c $< -o $@

TEST_BINS += $(SIMT)/test_sim_jacobian
TESTS     += $(SIMT)/test_sim_jacobian

# The steering solver on every steered model (models/ and tests/models/).
$(SIMT)/test_steer: $(SIMT)/test_steer.o $(BUILD)/tests/model_check.o $(BUILD)/runtime/steer.o $(TEST_MODEL_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ $(SIM_TEST_LIBS) -o $@

$(SIMT)/test_steer.o: tests/test_steer.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(DEPFLAGS) $(GSL_CFLAGS) -Itests -c $< -o $@

TEST_BINS += $(SIMT)/test_steer
TESTS     += $(SIMT)/test_steer

# The (1,1) planner and controller on every car-like model of the registry.
$(SIMT)/test_car: $(SIMT)/test_car.o $(BUILD)/runtime/plan.o $(BUILD)/runtime/plan_path.o $(BUILD)/runtime/steer.o \
                  $(BUILD)/runtime/control.o $(BUILD)/runtime/dynamics.o $(BUILD)/runtime/definite.o \
                  $(TEST_MODEL_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ $(SIM_TEST_LIBS) -o $@

TEST_BINS += $(SIMT)/test_car
TESTS     += $(SIMT)/test_car

# The shared evaluation of H, h and E and the solves on it, every model.
$(SIMT)/test_dynamics: $(SIMT)/test_dynamics.o $(BUILD)/tests/model_check.o $(BUILD)/runtime/dynamics.o \
                       $(BUILD)/runtime/definite.o $(TEST_MODEL_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ $(SIM_TEST_LIBS) -o $@

$(SIMT)/test_dynamics.o: tests/test_dynamics.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(DEPFLAGS) $(GSL_CFLAGS) -Itests -c $< -o $@

TEST_BINS += $(SIMT)/test_dynamics
TESTS     += $(SIMT)/test_dynamics

# The number printer and the line writer (runtime/io/shortest_double.h, line_buf.h).
$(SIMT)/test_number_output: $(SIMT)/test_number_output.o $(WS_LINE_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ $(SIM_TEST_LIBS) -o $@

TEST_BINS += $(SIMT)/test_number_output
TESTS     += $(SIMT)/test_number_output
