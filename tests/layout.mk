# The rooms of gen/ and runtime/ include only what the README allows.
TESTS += tests/layering.sh
