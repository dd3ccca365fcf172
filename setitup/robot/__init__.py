"""From a layout to a robot: the order of moves (``ordering``, no simulator), scrambled start
states (``scramble``), and a simulated Franka Panda that carries the moves out (``sim``,
PyBullet, imported only there)."""
