package org.smas.fcl;

import org.smas.fcl.membership.Membership;

/** A named linguistic term of a variable. */
public record Term(String name, Membership membership) {
}
