# Command-line tools: one subdirectory per tool.
foreach(tool lins-decode lins-record lins-sim lins-eval lins-listen)
  add_subdirectory(${tool})
endforeach()
