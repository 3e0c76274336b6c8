package EDU.cmu.cs.coral.util;

import java.util.Hashtable;

/** A robot's key–value store ({@code getDictionary()}); no stock team uses it. */
public class TBDictionary extends Hashtable<Object, Object> {
    private static final long serialVersionUID = 1L;
}
