# error: the tree file is empty
