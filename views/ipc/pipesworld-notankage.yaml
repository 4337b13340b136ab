# Views of IPC 2004 pipesworld without tankage (typed STRIPS;
# ../../../shared/benchmarks/extended/pipesworld-notankage/domain.pddl): the
# network and which batch is where in it first, then which products may touch
# in a pipe, last the two-phase push/pop protocol of the pipes.
groups:
  network:  [connect, unitary, not-unitary]
  batches:  ["on", first, last, follow]
  products: [is-product, may-interface]
  protocol: [normal, push-updating, pop-updating]
views:
  - [network, batches]
  - [network, batches, products]
  - [network, batches, products, protocol]
