# The child that dies with its parent (child_process/tied_child.h): real processes (/bin/sleep,
# /bin/sh), every wait bounded. process_watch.h serves the console's and the sweep's tests too.
testbed_add_test(NAME child_process_test SOURCES tied_child_test.cc LIBS testbed_child_process)
