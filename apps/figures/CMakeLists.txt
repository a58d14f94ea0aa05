# tactex::figures - the pictures the tactex program writes (score maps, task pictures,
# reconstructions against the truth, campaign box and line plots), drawn with PLplot's
# pngcairo device. The headers speak Eigen and std only; PLplot stays inside src/.
tactex_add_folder_library(figures)
target_link_libraries(tactex_figures PUBLIC Eigen3::Eigen PRIVATE tactex::geometry PkgConfig::PLPLOT)
