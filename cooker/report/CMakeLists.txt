# Reports and dumps: image files through OpenImageIO.
glim_add_library(glim_report image_file.cpp)
target_link_libraries(glim_report PRIVATE PkgConfig::OIIO)
