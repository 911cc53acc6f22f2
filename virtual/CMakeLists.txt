# Virtual robot controllers: the simulated cell served on a real robot's own protocols.
add_subdirectory(ur)
add_subdirectory(sensor)
add_subdirectory(abb)
