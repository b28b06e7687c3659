# The posture planner (classes (3,0), (2,1), (1,2)) and the input-rank test
# on every model of the registry (models/ and tests/models/); the closed-loop
# runs are in tests/wheelsim_posture.sh and tests/wheelsim_models.sh.
$(SIMT)/test_posture: $(SIMT)/test_posture.o $(BUILD)/runtime/plan_posture.o \
                      $(BUILD)/runtime/control_posture.o $(BUILD)/runtime/steer.o \
                      $(BUILD)/runtime/dynamics.o $(BUILD)/runtime/definite.o \
                      $(BUILD)/runtime/plan.o $(BUILD)/runtime/plan_path.o $(TEST_MODEL_OBJS)
	$(CC) $(LDFLAGS_SAN) $^ $(SIM_TEST_LIBS) -o $@

TEST_BINS += $(SIMT)/test_posture
TESTS     += $(SIMT)/test_posture tests/wheelsim_posture.sh
