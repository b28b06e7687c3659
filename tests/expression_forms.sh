#!/bin/sh
# Any expression of the grammar is accepted, whatever its form: a model
# written with atan of a quotient, with the trigonometry of a parameter
# angle, or with a geared steering angle g*delta, has the dynamics of the
# same robot written with atan2, the angle's position, or delta
# (build/tests/test_same_dynamics --pairs, 100 random states).
set -u
BUILD=${BUILD:-build}
"$BUILD/tests/test_same_dynamics" --pairs \
    models/mecanum4.toml tests/models/mecanum4_atan.toml \
    models/ackermann.toml tests/forms/ackermann_angle.toml \
    models/bicycle.toml tests/forms/bicycle_geared.toml
