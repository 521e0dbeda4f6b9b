# Cluster test programs: name, expected exit status, sources. The expected
# stdout of each is cluster/<name>.expected (exact bytes). Same format as
# tests/tests.cmake: EXIT is the exit status gap8sim must end with (70: guest
# fault, 71: deadlock), STDERR a regular expression its diagnostics must match.
gap8_test(cl_hello      EXIT 0 SOURCES cl_hello.c)
gap8_test(cl_fork_join  EXIT 0 SOURCES cl_fork_join.c)
gap8_test(cl_barrier    EXIT 0 SOURCES cl_barrier.c)
