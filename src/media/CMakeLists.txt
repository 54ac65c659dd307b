# media: the video encoder (ffmpeg through a pipe), PNG reading and writing, the chart canvas.
marionette_add_layer(media
  image.cpp
  plot.cpp
  video_encoder.cpp
)
# PNGs and the charts' text: stb_image, stb_image_write (libstb) and stb_easy_font (Debian:
# libstb-dev); without them no PNG is read or written, and the commands say so
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(STB QUIET IMPORTED_TARGET stb)
endif()
if(STB_FOUND)
  target_link_libraries(marionette_media PRIVATE PkgConfig::STB)
  target_compile_definitions(marionette_media PRIVATE MARIONETTE_HAVE_STB)
else()
  message(STATUS "marionette: stb not found, no PNG is read or written (apt-get install libstb-dev)")
endif()
