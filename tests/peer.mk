# Independent cross-check against Simbody: a HILARE built from bodies, joints
# and no-slip constraints, run beside wheelsim on the frozen paper model.
#
# Simbody's pkg-config flags use -I, so its headers would trip -Werror; they
# are turned into -isystem. The later -std=c++17 overrides its -std=c++11.
SIMBODY_CFLAGS = $(patsubst -I%,-isystem %,$(shell pkg-config --cflags simbody))
SIMBODY_LIBS   = $(shell pkg-config --libs simbody)
PEER_CXXFLAGS  = $(SIMBODY_CFLAGS) -std=c++17 $(WARN) $(CXXFLAGS) $(SAN)

$(BUILD)/peer/simbody_hilare: tests/peer/simbody_hilare.cpp
	@mkdir -p $(dir $@)
	$(CXX) $(PEER_CXXFLAGS) $< -o $@ $(LDFLAGS_SAN) $(SIMBODY_LIBS)

TEST_BINS += $(BUILD)/peer/simbody_hilare $(BUILD)/tests/sim/wheelsim_all
TESTS     += tests/peer_simbody.sh
