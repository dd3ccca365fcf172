"""Pictures of layouts: ``topdown`` (Pillow, the table from above) and ``scene3d`` (PyBullet's
TinyRenderer over trimesh primitives, headless). Both return PNG bytes, so callers decide where
and how atomically to write them."""
