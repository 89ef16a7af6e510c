# Hostile input (issue 12): what the readers refuse at once, size caps,
# allocation failure, bounded fill cost. Included by CMakeLists.txt (its
# variables: RUN, DATA, SCEN, PLAN, GEN, CHECK, WORK; cli_test()).
