# Seeded, platform-independent random numbers (header only).
negrasp_test(NAME random_test SOURCES random_test.cc)
