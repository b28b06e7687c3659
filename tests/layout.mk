# The house: rooms include only what the README allows, and files and
# functions stay within the lengths a reader takes in.
TESTS += tests/layering.sh tests/house_limits.sh
