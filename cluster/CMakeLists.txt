# btfx_cluster: compression across MPI ranks (`mpirun -np N btfx compress`; OpenMPI from Debian). It
# needs compress/ and format/ and nothing above them; only the btfx command links it.
add_library(btfx_cluster STATIC mpi_compress.cpp)
target_include_directories(btfx_cluster PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_cluster PUBLIC btfx_compress btfx_format btfx_base PRIVATE MPI::MPI_CXX)
btfx_target_defaults(btfx_cluster)
