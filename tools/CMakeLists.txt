# tools/: the switchopt command line (cli/); generators/ holds the Python scripts that write the URDF and
# the scene files, setup.sh installs and builds. Only cli/ is compiled.
add_subdirectory(cli)
