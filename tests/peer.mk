# Independent cross-checks against Simbody: HILARE and a bicycle built from
# bodies, joints and no-slip constraints, run beside wheelsim on frozen copies
# of their models (tests/models/).
#
# Simbody's pkg-config flags use -I, so its headers would trip -Werror; they
# are turned into -isystem. The later -std=c++17 overrides its -std=c++11.
SIMBODY_CFLAGS = $(patsubst -I%,-isystem %,$(shell pkg-config --cflags simbody))
SIMBODY_LIBS   = $(shell pkg-config --libs simbody)
PEER_CXXFLAGS  = $(SIMBODY_CFLAGS) -std=c++17 $(WARN) $(CXXFLAGS) $(SAN)

PEERS := simbody_hilare simbody_bicycle

$(BUILD)/peer/%.o: tests/peer/%.cpp
	@mkdir -p $(dir $@)
	$(CXX) $(PEER_CXXFLAGS) $(DEPFLAGS) -c $< -o $@

$(PEERS:%=$(BUILD)/peer/%): $(BUILD)/peer/%: $(BUILD)/peer/%.o $(BUILD)/peer/peer_common.o
	$(CXX) $^ -o $@ $(LDFLAGS_SAN) $(SIMBODY_LIBS)

TEST_BINS += $(PEERS:%=$(BUILD)/peer/%) $(BUILD)/tests/sim/wheelsim_all
TESTS     += tests/peer_simbody.sh
