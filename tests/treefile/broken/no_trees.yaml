# error: the file defines no trees
main_tree_to_execute: Main  # error: main tree 'Main' is not defined (hint: trees: none)
