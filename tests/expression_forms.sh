#!/bin/sh
# Any expression of the grammar is accepted, whatever its form: a model
# written with atan of a quotient, or with the trigonometry of a parameter
# angle, has the dynamics of the same robot written with atan2 and the
# angle's position (build/tests/test_same_dynamics --pairs, 100 random states).
set -u
BUILD=${BUILD:-build}
"$BUILD/tests/test_same_dynamics" --pairs \
    models/mecanum4.toml tests/models/mecanum4_atan.toml \
    models/ackermann.toml tests/forms/ackermann_angle.toml
