# Reports and dumps: image files through OpenImageIO.
glim_add_library(glim_report image_file.cpp)
target_link_libraries(glim_report PRIVATE PkgConfig::OIIO)

# Quality/time sweep reports (CSV, markdown, SVG plot): text only, so no OpenImageIO;
# the level writer's writeFileAtomically puts the files in place.
glim_add_library(glim_sweep_report sweep_report.cpp sweep_svg.cpp)
target_link_libraries(glim_sweep_report PRIVATE glim_level_writer)
