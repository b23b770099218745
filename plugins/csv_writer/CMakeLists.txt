gouge_add_plugin(csv_writer SOURCES csv_series.cpp)
target_compile_options(gouge_plugin_csv_writer PRIVATE ${GOUGE_WARNINGS})
