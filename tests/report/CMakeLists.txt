# Sweep reports: Pareto front, CSV and markdown text, the SVG read back through libxml2, atomic writes.
glim_add_test(test_sweep_report sweep_report_test.cpp)
target_link_libraries(test_sweep_report PRIVATE glim_sweep_report LibXml2::LibXml2)
