# Run tables: wheelsim --table (slices, draws, trajectories, bad tables and
# rows) and scripts/sweep on GNU parallel and on a one-node Slurm cluster
# that the test starts itself.
TESTS += tests/wheelsim_table.sh tests/sweep_engines.sh
