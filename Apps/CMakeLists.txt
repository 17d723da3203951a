add_subdirectory(densecorr)
