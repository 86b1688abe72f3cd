biosca2013:
  type: thesis
  title: Desarrollo de un simulador de la cinemática de la pierna de un robot humanoide
  author: Biosca Molina, Adolfo
  date: 2013
  genre: Trabajo fin de máster (master's thesis), directed by F. Rodríguez Díaz and R. González Sánchez
  publisher: Universidad de Almería
murray1994:
  type: book
  title: A Mathematical Introduction to Robotic Manipulation
  author:
    - "Murray, Richard M."
    - "Li, Zexiang"
    - "Sastry, S. Shankar"
  date: 1994
  publisher: CRC Press
lynch2017:
  type: book
  title: "Modern Robotics: Mechanics, Planning, and Control"
  author:
    - "Lynch, Kevin M."
    - "Park, Frank C."
  date: 2017
  publisher: Cambridge University Press
sola2018:
  type: article
  title: A micro Lie theory for state estimation in robotics
  author:
    - "Solà, Joan"
    - "Deray, Jeremie"
    - "Atchuthan, Dinesh"
  date: 2018
  url: https://arxiv.org/abs/1812.01537
paden1985:
  type: thesis
  title: Kinematics and Control of Robot Manipulators
  author: Paden, Bradley E.
  date: 1985
  genre: PhD thesis
  publisher: University of California, Berkeley
kahan1983:
  type: misc
  title: Lectures on computational aspects of geometry
  author: Kahan, William
  date: 1983
  genre: Unpublished lecture notes
  publisher: University of California, Berkeley
elias2022:
  type: article
  title: "IK-Geo: Unified robot inverse kinematics using subproblem decomposition"
  author:
    - "Elias, Alexander J."
    - "Wen, John T."
  date: 2022
  url: https://arxiv.org/abs/2211.05737
barfoot2014:
  type: article
  title: Associating uncertainty with three-dimensional poses for use in estimation problems
  author:
    - "Barfoot, Timothy D."
    - "Furgale, Paul T."
  date: 2014
  parent:
    type: periodical
    title: IEEE Transactions on Robotics
    volume: 30
    issue: 3
shoemake1992:
  type: chapter
  title: Uniform random rotations
  author: Shoemake, Ken
  date: 1992
  parent:
    type: book
    title: Graphics Gems III
    publisher: Academic Press
pinocchio:
  type: web
  title: "Pinocchio: a C++ library for rigid multi-body dynamics"
  author:
    - "Carpentier, Justin"
    - "Mansard, Nicolas"
    - "others"
  url: https://github.com/stack-of-tasks/pinocchio
sophus:
  type: web
  title: "Sophus: C++ and Rust implementations of Lie groups"
  author: Strasdat, Hauke
  url: https://github.com/strasdat/Sophus
manif:
  type: web
  title: "manif: a small header-only library for Lie theory"
  author:
    - "Deray, Jeremie"
    - "Solà, Joan"
  url: https://github.com/artivis/manif
mrlib:
  type: web
  title: Modern Robotics code library (Python)
  author:
    - "Lynch, Kevin M."
    - "Park, Frank C."
  url: https://github.com/NxRLab/ModernRobotics
pytransform3d:
  type: web
  title: "pytransform3d: 3D transformations for Python"
  author: Fabisch, Alexander
  url: https://github.com/dfki-ric/pytransform3d
ikgeo:
  type: web
  title: "ik-geo: inverse kinematics by subproblem decomposition (Rust)"
  author:
    - "Elias, Alexander J."
    - "Wen, John T."
  url: https://github.com/rpiRobotics/ik-geo
kcrate:
  type: web
  title: "k: kinematics library for Rust"
  author: Ogura, Takashi
  url: https://github.com/openrr/k
clarabel:
  type: article
  title: "Clarabel: An interior-point solver for conic programs with quadratic objectives"
  author:
    - "Goulart, Paul J."
    - "Chen, Yuwen"
  date: 2024
  url: https://arxiv.org/abs/2405.12762
nalgebra:
  type: web
  title: "nalgebra: linear algebra library for Rust"
  author: Crozet, Sébastien
  url: https://nalgebra.rs
numdual:
  type: web
  title: "num-dual: generalized (hyper) dual numbers for automatic differentiation"
  author:
    - "Rehner, Philipp"
    - "Bauer, Gernot"
  url: https://github.com/itt-ustutt/num-dual
cargomutants:
  type: web
  title: "cargo-mutants: mutation testing for Rust"
  author: Pool, Martin
  url: https://mutants.rs
z3:
  type: article
  title: "Z3: An efficient SMT solver"
  author:
    - "de Moura, Leonardo"
    - "Bjørner, Nikolaj"
  date: 2008
  parent:
    type: proceedings
    title: Tools and Algorithms for the Construction and Analysis of Systems (TACAS)
gappa:
  type: article
  title: Assisted verification of elementary functions using Gappa
  author:
    - "de Dinechin, Florent"
    - "Lauter, Christoph"
    - "Melquiond, Guillaume"
  date: 2006
  parent:
    type: proceedings
    title: ACM Symposium on Applied Computing
sympy:
  type: article
  title: "SymPy: symbolic computing in Python"
  author:
    - "Meurer, Aaron"
    - "others"
  date: 2017
  parent:
    type: periodical
    title: PeerJ Computer Science
    volume: 3
faer:
  type: web
  title: "faer: linear algebra for Rust"
  author: El Kazdadi, Sarah
  url: https://faer.veganb.tw
beeson2015trac:
  type: article
  title: "TRAC-IK: An open-source library for improved solving of generic inverse kinematics"
  author:
    - "Beeson, Patrick"
    - "Ames, Barrett"
  date: 2015
  page-range: 928-935
  parent:
    type: proceedings
    title: 2015 IEEE-RAS 15th International Conference on Humanoid Robots (Humanoids)
