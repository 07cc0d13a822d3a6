# The libFuzzer targets of the readers, vtkbtf_fuzz_<name> from fuzz_<name>.cxx:
# ubo2014 (vtkBTFUBO2014Reader), ubo2014_model (vtkBTFUBO2014ModelReader),
# sample (vtkBTFSampleReader), model (vtkBTFModelReader), image_folder
# (vtkBTFImageFolderReader). Included by this folder and by the IO module's
# tests, which run each for 10 s in the fuzz build (scripts/fuzz.sh).
set(vtkbtf_fuzz_targets ubo2014 ubo2014_model sample model image_folder)
