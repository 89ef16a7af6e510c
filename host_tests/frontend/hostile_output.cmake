# Outputs under failure (issue 12): failed writes, option values, control
# characters, atomic files under kill -9. Included by CMakeLists.txt (its
# variables: RUN, DATA, SCEN, PLAN, GEN, CHECK, WORK; cli_test()).
