"""The language-embedded map (paper §4.1): encoders, sparse voxel fusion, the
traversability grid, and the §4.3 query. See ``README.md`` beside this file."""
