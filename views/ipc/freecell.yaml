# Views of IPC 2000 freecell (typed STRIPS; ../../../shared/benchmarks/extended/
# freecell/domain.pddl): where the cards lie and which may go where first, the
# count of free cells and free columns later.
groups:
  cards:     ["on", incell, clear, home, bottomcol, canstack, suit, value, successor]
  resources: [cellspace, colspace]
views:
  - [cards]
  - [cards, resources]
