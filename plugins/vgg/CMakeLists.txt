# The Oxford VGG multiview data format: reader, line report, and import into plucker model directories.
plucker_add_plugin(vgg LINK plucker_core plucker_colmap plucker_model)
