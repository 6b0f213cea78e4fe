# The front ends over the libraries, each a folder: the figures and viewer (figures/, a library
# the jobs and Python draw with), the jobs layer (jobs/: one request, option table and run
# function per job), the program (program/) and the Python module (python/, from the top level).
add_subdirectory(figures)
add_subdirectory(jobs)
add_subdirectory(program)
