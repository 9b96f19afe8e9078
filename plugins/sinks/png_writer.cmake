# png_writer (png_writer/): the PNG writer of the sinks that write pictures, shared by
# sink.images and sink.trajectory (one definition of perspecta::sinks::write_png, so that both
# sinks' libraries link together). Each includes this file; the guard keeps one definition, and
# a filtered build (PERSPECTA_PLUGINS) of either one still has it. png_writer/ has no
# CMakeLists.txt of its own: it is not a plugin.
if(TARGET png_writer)
  return()
endif()
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
set(_png_writer ${CMAKE_CURRENT_LIST_DIR}/png_writer)
add_library(png_writer STATIC ${_png_writer}/png_writer.cpp)
target_include_directories(png_writer PUBLIC ${_png_writer}/include)
target_link_libraries(png_writer PUBLIC perspecta_sdk PRIVATE opencv_core opencv_imgcodecs)
