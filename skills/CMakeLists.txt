add_subdirectory(runtime)
add_subdirectory(library)
add_subdirectory(app)
