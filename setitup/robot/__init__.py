"""From a layout to a robot: the order of moves (``ordering``, no simulator), scrambled start
states (``scramble``), and a simulated Franka Panda that carries the moves out (``sim``,
PyBullet, imported only there)."""

#: Metres per table unit: the paper's laptop (1.03 units wide) is 33 cm, and its 3 x 2 table a
#: 96 x 64 cm one the Panda reaches across.
SCALE = 0.32
