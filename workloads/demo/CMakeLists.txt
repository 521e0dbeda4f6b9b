# hello is also listed in the test manifest (its output is deterministic).
gap8_test(hello EXIT 0 SOURCES hello.c)
